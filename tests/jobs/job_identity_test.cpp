// Job identity: the FNV-1a 128 hash, invariance under what does not change
// a result (axis order, key order, wall-time limits), change under what
// does.
#include "tailsweep/jobs/job_identity.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace tailsweep::jobs {
namespace {

using Json = nlohmann::ordered_json;

/// Two designs, a small grid and two transition cases.
Json base_json() {
  return Json::parse(R"({"title": "identity", "seed": 3,
    "axes": {"airspeed": [0, 6, 12], "pitch": [-90, -45, 0], "m": [0.8, 0.95], "S": [0.15, 0.17]},
    "transitions": [{"objective": "forward_J1", "u0": [0, 2], "w0": 0, "intervals": 8, "time_limit": 60}]})");
}

std::vector<JobId> ids_of(const Json& j) {
  const Spec spec = parse_spec(j);
  return job_ids(spec, JobList(spec));
}

/// The identities of one kind of job, as a set.
std::set<JobId> of_kind(const Json& j, JobKind kind) {
  const Spec spec = parse_spec(j);
  const JobList jobs(spec);
  std::set<JobId> out;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (jobs[i].kind == kind) out.insert(job_id(spec, jobs, i));
  return out;
}

TEST(JobIdentity, Fnv1a128MatchesTheReferenceValues) {
  // The FNV reference: the empty input gives the offset basis.
  EXPECT_EQ(fnv1a_128("").hex(), "6c62272e07bb014262b821756295c58d");
  EXPECT_EQ(fnv1a_128("a").hex(), "d228cb696f1a8caf78912b704e4a8964");
  EXPECT_EQ(fnv1a_128("foobar").hex(), "343e1662793c64bf6f0d3597ba446f18");
}

TEST(JobIdentity, EveryJobOfASweepHasItsOwnIdentity) {
  const std::vector<JobId> ids = ids_of(base_json());
  EXPECT_EQ(std::set<JobId>(ids.begin(), ids.end()).size(), ids.size());
  EXPECT_EQ(ids.size(), 4u * 2 + 4u * 3);  // 4 designs x 2 cases, 4 designs x 3 airspeeds
}

TEST(JobIdentity, InvariantUnderReorderingAxesAndKeys) {
  Json swapped = Json::parse(R"({"title": "identity", "seed": 3,
    "transitions": [{"w0": 0, "u0": [0, 2], "intervals": 8, "objective": "forward_J1", "time_limit": 60}],
    "axes": {"S": [0.15, 0.17], "pitch": [-90, -45, 0], "m": [0.8, 0.95], "airspeed": [0, 6, 12]}})");
  // The designs come in another order (S slowest), so the jobs sit at other
  // indices; each keeps its identity.
  EXPECT_NE(ids_of(swapped), ids_of(base_json()));
  for (JobKind kind : {JobKind::kTransition, JobKind::kStaticColumn})
    EXPECT_EQ(of_kind(swapped, kind), of_kind(base_json(), kind));
}

TEST(JobIdentity, InvariantUnderWallTimeLimitsAndTheSameValueInOtherUnits) {
  Json limit = base_json();
  limit["transitions"][0]["time_limit"] = 5;
  limit["trim"]["time_limit"] = 30;  // a static job's wall-time limit
  EXPECT_EQ(ids_of(limit), ids_of(base_json()));
  // An axis given as start/stop/num with the same values.
  Json ranged = base_json();
  ranged["axes"]["airspeed"] = Json::parse(R"({"start": 0, "stop": 12, "num": 3})");
  EXPECT_EQ(ids_of(ranged), ids_of(base_json()));
}

TEST(JobIdentity, AColumnKeepsItsIdentityWhenTheGridGainsAirspeeds) {
  Json more = base_json();
  more["axes"]["airspeed"] = Json::parse("[0, 3, 6, 9, 12]");
  const std::set<JobId> before = of_kind(base_json(), JobKind::kStaticColumn);
  const std::set<JobId> after = of_kind(more, JobKind::kStaticColumn);
  EXPECT_TRUE(std::includes(after.begin(), after.end(), before.begin(), before.end()));
  EXPECT_EQ(after.size(), before.size() + 4 * 2);
}

/// A mutation of the spec and the kinds of job whose results it changes.
struct Mutation {
  const char* what;
  const char* patch;  // JSON merge patch of base_json()
  bool static_changes;
  bool transitions_change;
};

TEST(JobIdentity, ChangesWithEveryResultChangingInput) {
  const std::vector<Mutation> mutations{
      {"pitch list", R"({"axes": {"pitch": [-90, -40, 0]}})", true, false},
      {"vehicle parameter", R"({"vehicle": {"Cmq": -7.5}})", true, true},
      {"trim method", R"({"trim": {"method": "paper"}})", true, true},
      {"trim option", R"({"trim": {"curve_alpha_samples": 51}})", true, true},
      {"seed", R"({"seed": 4})", true, true},
      {"objective", R"({"transitions": [{"objective": "forward_J2", "u0": [0, 2], "w0": 0, "intervals": 8}]})",
       false, true},
      {"actuator", R"({"transitions": [{"objective": "forward_J1", "actuator": "ideal", "u0": [0, 2], "w0": 0,
        "intervals": 8}]})", false, true},
      {"initial state", R"({"transitions": [{"objective": "forward_J1", "u0": [0, 2], "w0": 1, "intervals": 8}]})",
       false, true},
      {"target", R"({"transitions": [{"objective": "forward_J1", "final_airspeed": 14, "u0": [0, 2], "w0": 0,
        "intervals": 8}]})", false, true},
      {"intervals", R"({"transitions": [{"objective": "forward_J1", "u0": [0, 2], "w0": 0, "intervals": 9}]})",
       false, true},
      {"starts", R"({"transitions": [{"objective": "forward_J1", "u0": [0, 2], "w0": 0, "intervals": 8,
        "starts": 2}]})", false, true},
      {"weights", R"({"transitions": [{"objective": "forward_J1", "u0": [0, 2], "w0": 0, "intervals": 8,
        "weights": {"time": 2}}]})", false, true},
  };
  const auto columns = of_kind(base_json(), JobKind::kStaticColumn);
  const auto cases = of_kind(base_json(), JobKind::kTransition);
  for (const Mutation& m : mutations) {
    Json j = base_json();
    j.merge_patch(Json::parse(m.patch));
    const auto c = of_kind(j, JobKind::kStaticColumn);
    const auto t = of_kind(j, JobKind::kTransition);
    std::vector<JobId> common;
    std::set_intersection(c.begin(), c.end(), columns.begin(), columns.end(), std::back_inserter(common));
    EXPECT_EQ(common.empty(), m.static_changes) << m.what;
    common.clear();
    std::set_intersection(t.begin(), t.end(), cases.begin(), cases.end(), std::back_inserter(common));
    EXPECT_EQ(common.empty(), m.transitions_change) << m.what;
  }
}

/// The identity of the transition case of `j` from initial state u0 = 0 (its first case).
JobId first_case(const Json& j) {
  const Spec spec = parse_spec(j);
  const JobList jobs(spec);
  const JobId id = job_id(spec, jobs, jobs.case_job(0));
  EXPECT_EQ(id, job_ids(spec, jobs)[jobs.case_job(0)]);  // one job and all jobs agree
  return id;
}

TEST(JobIdentity, ASeededCaseChangesWithItsSeedGroupAndAnUnseededOneDoesNot) {
  Json j = base_json();
  j["transitions"][0].erase("time_limit");
  const JobId seeded = first_case(j);
  // The neighbour's start changes, the case's own inputs do not.
  Json moved = j;
  moved["transitions"][0]["u0"] = Json::array({0, 3});
  EXPECT_NE(first_case(moved), seeded);
  // A sibling added to the group.
  Json sibling = j;
  sibling["transitions"][0]["objective"] = Json::array({"forward_J1", "forward_J2"});
  EXPECT_NE(first_case(sibling), seeded);
  // Another seeding, the same group.
  Json siblings_only = j;
  siblings_only["transitions"][0]["seeding"] = "siblings";
  EXPECT_NE(first_case(siblings_only), seeded);
  // Without seeding a case is its own group: its neighbours do not matter.
  Json none = j, none_moved = moved;
  none["transitions"][0]["seeding"] = "none";
  none_moved["transitions"][0]["seeding"] = "none";
  EXPECT_EQ(first_case(none), first_case(none_moved));
  Json alone = j;
  alone["transitions"][0]["u0"] = 0;
  EXPECT_EQ(first_case(none), first_case(alone));  // a group of one: the same case as unseeded
}

TEST(JobIdentity, PaperMethodColumnsDependOnTheirPlaceInTheGrid) {
  // The paper method seeds each point's search by its index in the grid:
  // the same column at another place is another job.
  Json paper = base_json();
  paper["trim"] = Json::parse(R"({"method": "paper"})");
  Json more = paper;
  more["axes"]["airspeed"] = Json::parse("[0, 3, 6, 9, 12]");
  const auto before = of_kind(paper, JobKind::kStaticColumn);
  const auto after = of_kind(more, JobKind::kStaticColumn);
  std::vector<JobId> common;
  std::set_intersection(before.begin(), before.end(), after.begin(), after.end(), std::back_inserter(common));
  EXPECT_EQ(common.size(), 1u);  // design 0 at 0 m/s is column 0 in both
}

TEST(JobIdentity, HexIsThirtyTwoLowerCaseDigits) {
  const std::string hex = JobId{0x0123456789abcdefULL, 0xfedcba9876543210ULL}.hex();
  EXPECT_EQ(hex, "0123456789abcdeffedcba9876543210");
}

}  // namespace
}  // namespace tailsweep::jobs
