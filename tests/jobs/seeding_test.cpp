// Seeding phases of a seed group: the group ends as a fixpoint of seeding
// (re-solving any case from the final answers of its siblings and
// neighbours changes no answer), so that a basin reaches cases more than one
// step away from the case that found it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../jobs/src/compute.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace {

using namespace tailsweep;

/// Computes the one seed group of `spec_json` and checks that seeding any
/// case again, from every sibling's and neighbour's final answer, changes
/// no answer.
void expect_fixpoint(const char* spec_json) {
  const jobs::Spec spec = jobs::parse_spec(nlohmann::ordered_json::parse(spec_json));
  const jobs::JobList list(spec);
  ASSERT_EQ(list.groups().size(), 1u);
  const std::vector<model::Vehicle> vehicles{spec.base_vehicle};
  const std::vector<outputs::TransitionCase> cases = jobs::internal::compute_group(spec, list, vehicles, 0);
  const std::vector<std::size_t>& members = list.groups().front();
  ASSERT_EQ(cases.size(), members.size());
  const std::vector<char> all(members.size(), 1);
  for (std::size_t i = 0; i < members.size(); ++i) {
    ASSERT_EQ(cases[i].result.status, engine::TransitionStatus::kConverged) << cases[i].result.message;
    const engine::TransitionSetup setup =
        engine::transition_setup(vehicles[0], spec.transitions[list.cases()[members[i]].transition].options);
    const outputs::TransitionCase again =
        jobs::internal::seed_case(spec, list, vehicles, members[i], cases[i], cases, all, setup);
    EXPECT_EQ(again.result.objective_value, cases[i].result.objective_value)
        << "case " << i << " improves when seeded again from its neighbours' final answers";
    EXPECT_GT(again.result.starts_tried, cases[i].result.starts_tried) << "case " << i << " was not seeded again";
  }
}

TEST(Seeding, TheGroupEndsAsAFixpointOfSeeding) {
  // Backward J2 over a 3 x 3 grid of initial states (no siblings): with one
  // seeding phase from the first-phase answers, the corners (-5, -20) and
  // (5, -10) keep a poor basin that their neighbours found only by seeding.
  expect_fixpoint(R"({"title": "backward J2 grid", "seed": 1,
    "transitions": [{"objective": "backward_J2", "u0": [-5, 0, 5], "w0": [-20, -15, -10]}]})");
}

TEST(Seeding, ASmallGroupEndsAsAFixpoint) {
  // Two objectives at two initial states on a short grid (fast enough for
  // the sanitizer stage): siblings and neighbours both seed.
  expect_fixpoint(R"({"title": "small group", "seed": 1,
    "transitions": [{"objective": ["forward_J1", "forward_J2"], "u0": [0, 1], "intervals": 10, "substeps": 3,
                     "starts": 1, "coarse_intervals": 0}]})");
}

}  // namespace
