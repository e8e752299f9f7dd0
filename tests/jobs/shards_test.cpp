// Shards: every job in exactly one shard, deterministically, the shards'
// expected costs within one job of each other (greedy longest-first), the
// expected cost growing with the work a job does, and a seed group's cases
// scheduled as one job in one shard.
#include "../../jobs/src/shards.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "tailsweep/jobs/spec.hpp"

namespace tailsweep::jobs::internal {
namespace {

using Json = nlohmann::ordered_json;

/// Three designs, a grid of 7 columns and transition cases of two sizes,
/// each case its own job (`seeding` as given).
Spec mixed_spec(const std::string& seeding = "none") {
  return parse_spec(Json::parse(R"({"title": "shards", "seed": 2,
    "axes": {"airspeed": {"start": 0, "stop": 18, "num": 7}, "pitch": {"start": -90, "stop": 0, "num": 9},
             "m": [0.8, 0.87, 0.95]},
    "transitions": [{"objective": "forward_J1", "u0": [0, 3], "w0": 0, "intervals": 6, "starts": 1,
                     "seeding": ")" + seeding + R"("},
                    {"objective": "forward_J1", "u0": 0, "w0": 0, "intervals": 12, "starts": 2}]})"));
}

std::vector<double> shard_loads(const Spec& spec, const JobList& jobs, const std::vector<std::uint32_t>& shard,
                                std::uint32_t count) {
  std::vector<double> load(count, 0.0);
  for (std::size_t j = 0; j < jobs.size(); ++j) load.at(shard[j]) += expected_cost(spec, jobs, j);
  return load;
}

TEST(Shards, ExpectedCostGrowsWithTheWorkOfAJob) {
  const Spec spec = mixed_spec();
  const JobList jobs(spec);
  double column = -1, small = -1, large = -1;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const double c = expected_cost(spec, jobs, j);
    if (jobs[j].kind == JobKind::kStaticColumn) {
      column = c;
    } else if (spec.transitions[jobs.cases()[jobs[j].index].transition].options.intervals == 6) {
      small = c;
    } else {
      large = c;
    }
  }
  EXPECT_EQ(column, static_cast<double>(spec.pitch_rad.size()));  // one unit per trim point
  EXPECT_GT(small, column);
  EXPECT_DOUBLE_EQ(large, small * 2 * 2);  // twice the intervals, twice the starts
}

TEST(Shards, LongestFirstOrdersByDecreasingCostTiesInJobOrder) {
  const Spec spec = mixed_spec();
  const JobList jobs(spec);
  const std::vector<std::size_t> order = longest_first(spec, jobs);
  ASSERT_EQ(order.size(), jobs.size());  // without seeding every job is scheduled
  for (std::size_t i = 1; i < order.size(); ++i) {
    const double a = expected_cost(spec, jobs, order[i - 1]), b = expected_cost(spec, jobs, order[i]);
    EXPECT_TRUE(a > b || (a == b && order[i - 1] < order[i])) << "at " << i;
  }
}

TEST(Shards, EveryJobInOneShardBalancedWithinTheLargestJob) {
  const Spec spec = mixed_spec();
  const JobList jobs(spec);
  double largest = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) largest = std::max(largest, expected_cost(spec, jobs, j));
  for (std::uint32_t count : {1u, 2u, 3u, 5u}) {
    const std::vector<std::uint32_t> shard = assign_shards(spec, jobs, count);
    ASSERT_EQ(shard.size(), jobs.size());
    EXPECT_EQ(shard, assign_shards(spec, jobs, count)) << "not deterministic for " << count;
    const std::vector<double> load = shard_loads(spec, jobs, shard, count);  // .at(): an index < count
    const auto [lo, hi] = std::minmax_element(load.begin(), load.end());
    // Greedy to the least loaded shard: the last job added to the fullest
    // shard went to the emptiest one, so they differ by at most that job.
    EXPECT_LE(*hi - *lo, largest) << count << " shards";
    EXPECT_GT(*lo, 0.0) << count << " shards: one is empty";
  }
}

TEST(Shards, ASeedGroupIsOneJobInOneShardCostingItsCasesAndTheirSeeds) {
  const Spec spec = mixed_spec("siblings+neighbours");
  const Spec unseeded = mixed_spec();
  const JobList jobs(spec), single(unseeded);
  ASSERT_EQ(jobs.size(), single.size());
  // The first group's two initial states are neighbours: per design one
  // job of two cases, each with its own start and its neighbour's.
  std::size_t scheduled = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) scheduled += jobs.scheduled(j);
  EXPECT_EQ(scheduled, jobs.size() - spec.design_count());
  const std::vector<std::size_t> order = longest_first(spec, jobs);
  EXPECT_EQ(order.size(), scheduled);
  for (std::size_t c = 0; c < jobs.cases().size(); ++c) {
    const std::vector<std::size_t>& group = jobs.groups()[jobs.group_of(c)];
    if (group.size() == 1) {
      EXPECT_DOUBLE_EQ(expected_cost(spec, jobs, c), expected_cost(unseeded, single, c));
    } else if (group.front() == c) {
      ASSERT_EQ(group.size(), 2u);
      EXPECT_DOUBLE_EQ(expected_cost(spec, jobs, c),
                       2 * 2 * expected_cost(unseeded, single, c));  // two cases, one start and one seed each
    } else {
      EXPECT_EQ(expected_cost(spec, jobs, c), 0.0);
    }
  }
  for (std::uint32_t count : {2u, 3u, 5u}) {
    const std::vector<std::uint32_t> shard = assign_shards(spec, jobs, count);
    for (std::size_t c = 0; c < jobs.cases().size(); ++c)
      EXPECT_EQ(shard[c], shard[jobs.groups()[jobs.group_of(c)].front()]) << "case " << c << ", " << count;
  }
}

}  // namespace
}  // namespace tailsweep::jobs::internal
