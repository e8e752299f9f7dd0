// One job computed (compute.hpp).
#include "compute.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <string>

#include <tbb/task_group.h>

#include "tailsweep/engine/transition.hpp"
#include "tailsweep/engine/trim.hpp"
#include "sensitivities.hpp"
#include "tsan_edges.hpp"

namespace tailsweep::jobs::internal {
namespace {

/// A column of `error` points, for a job that threw.
std::vector<engine::TrimPoint> failed_column(std::size_t n) {
  engine::TrimPoint p;
  p.status = engine::TrimStatus::kError;
  p.alpha_out = p.alpha_in = p.elevon = p.thrust = p.flight_path = p.residual =
      std::numeric_limits<double>::quiet_NaN();
  return std::vector<engine::TrimPoint>(n, p);
}

/// At most this many seeding phases per group.
constexpr int kSeedPhases = 8;

}  // namespace

outputs::TransitionCase compute_case(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                                     std::size_t c, std::optional<engine::TransitionSetup>& setup) {
  const CaseRow row = jobs.cases()[c];
  const TransitionCaseSpec& cs = spec.transitions[row.transition];
  outputs::TransitionCase out{row.design, cs.options.objective, cs.options.actuator, cs.options.initial,
                              cs.target_value, {}, {}};
  try {
    std::string error;
    setup = engine::checked_setup(vehicles[row.design], cs.options, error);
    if (!setup) {
      out.result.status = engine::TransitionStatus::kError;
      out.result.message = error;
      return out;
    }
    out.result = engine::solve_transition(vehicles[row.design], cs.options, *setup);
  } catch (const std::exception& e) {
    out.result.status = engine::TransitionStatus::kError;
    out.result.message = e.what();
  }
  return out;
}

outputs::TransitionCase seed_case(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                                  std::size_t c, outputs::TransitionCase own,
                                  const std::vector<outputs::TransitionCase>& group, const std::vector<char>& fresh,
                                  const engine::TransitionSetup& setup) {
  const CaseRow row = jobs.cases()[c];
  const TransitionCaseSpec& cs = spec.transitions[row.transition];
  std::vector<engine::WarmStart> warm;
  const auto add = [&](engine::StartKind kind, const std::vector<std::size_t>& from) {
    for (std::size_t k : from) {
      const std::size_t place = jobs.place_in_group(jobs.case_of(row.design, k));
      if (const outputs::TransitionCase& s = group.at(place);
          fresh.at(place) && s.result.status == engine::TransitionStatus::kConverged)
        warm.push_back({kind, s.result.commands});
    }
  };
  add(engine::StartKind::kSibling, cs.siblings);
  add(engine::StartKind::kNeighbour, cs.neighbours);
  if (warm.empty()) return own;
  try {
    own.result = engine::improve_transition(vehicles[row.design], cs.options, setup, std::move(own.result), warm);
  } catch (const std::exception& e) {
    own.result.status = engine::TransitionStatus::kError;
    own.result.message = std::string("seeded re-solve: ") + e.what();
  }
  return own;
}

std::vector<outputs::TransitionCase> compute_group(const Spec& spec, const JobList& jobs,
                                                   const std::vector<model::Vehicle>& vehicles, std::size_t g) {
  const std::vector<std::size_t>& members = jobs.groups()[g];
  std::vector<outputs::TransitionCase> own(members.size()), seeded(members.size());
  std::vector<std::optional<engine::TransitionSetup>> setups(members.size());  // each case's trims, once
  // Each phase reads only the one before: the answers do not depend on the order of the cases.
  // The sensitivities are of each case's final answer, computed with it.
  const auto finish = [&](std::size_t i, outputs::TransitionCase c) {
    if (!spec.sensitivity_parameters.empty()) {
      const CaseRow row = jobs.cases()[members[i]];
      c.sensitivity = case_sensitivity(spec, vehicles[row.design], row.transition, c.result);
    }
    return c;
  };
  const bool seeds = members.size() > 1;
  // One task per case (task_group, not parallel_for: a group's job is itself
  // a task of the runner, and nested parallel_for range trees add TBB
  // bookkeeping that the sanitizer run cannot see; the cases are few and long).
  const auto each = [&](const auto& body) {
    TaskEdges edges;
    tbb::task_group tasks;
    for (std::size_t i = 0; i < members.size(); ++i) tasks.run(edges.body([&body, i] { body(i); }));
    tasks.wait();
    edges.joined();
  };
  each([&](std::size_t i) {
    own[i] = compute_case(spec, jobs, vehicles, members[i], setups[i]);
    if (!seeds) own[i] = finish(i, std::move(own[i]));
  });
  if (!seeds) return own;
  // Seeding phases: each case re-solved from the converged answers that
  // the phase before gave its siblings and neighbours anew (the first
  // phase: all of them), until a phase gives none, so that a basin found by
  // one case reaches every case it can improve.
  using engine::TransitionStatus;
  std::vector<char> fresh(members.size(), 1);
  for (int phase = 0; phase < kSeedPhases && std::find(fresh.begin(), fresh.end(), 1) != fresh.end(); ++phase) {
    each([&](std::size_t i) {
      if (!setups[i]) seeded[i] = own[i];  // its set-up failed: an error result, kept
      else seeded[i] = seed_case(spec, jobs, vehicles, members[i], own[i], own, fresh, *setups[i]);
    });
    for (std::size_t i = 0; i < members.size(); ++i) {
      const engine::TransitionResult &before = own[i].result, &after = seeded[i].result;
      fresh[i] = after.status == TransitionStatus::kConverged &&
                 (before.status != TransitionStatus::kConverged || after.objective_value != before.objective_value);
      own[i] = std::move(seeded[i]);
    }
  }
  each([&](std::size_t i) { seeded[i] = finish(i, std::move(own[i])); });
  return seeded;
}

JournalColumn compute_column(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                             std::size_t k) {
  const ColumnRow row = jobs.columns()[k];
  const std::size_t n_pitch = spec.pitch_rad.size();
  JournalColumn out;
  const std::string where = "design " + std::to_string(row.design) + ", airspeed " +
                            std::to_string(spec.airspeed_mps[row.airspeed]) + " m/s: ";
  try {
    out.points = engine::trim_airspeed_column(vehicles[row.design], spec.airspeed_mps[row.airspeed], spec.pitch_rad,
                                              spec.trim, static_cast<std::uint64_t>(k) * n_pitch);
    const auto count = [&](engine::TrimStatus s) {
      return std::count_if(out.points.begin(), out.points.end(), [s](const engine::TrimPoint& p) { return p.status == s; });
    };
    if (const auto errors = count(engine::TrimStatus::kError); errors > 0)
      out.message = where + std::to_string(errors) + " point(s) with a non-finite residual";
    else if (const auto late = count(engine::TrimStatus::kTimeLimit); late > 0)
      out.message = where + "trim.time_limit (" + std::to_string(spec.trim.time_limit_s) + " s) reached, " +
                    std::to_string(late) + " pitch(es) not decided (status time_limit); no envelope for the design";
  } catch (const std::exception& e) {
    out.points = failed_column(n_pitch);
    out.message = where + e.what();
  }
  return out;
}

}  // namespace tailsweep::jobs::internal
