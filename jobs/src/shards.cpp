// Shards of a spec's jobs (shards.hpp).
#include "shards.hpp"

#include <algorithm>
#include <numeric>

#include "tailsweep/model/actuators.hpp"

namespace tailsweep::jobs::internal {

double expected_cost(const Spec& spec, const JobList& jobs, std::size_t j) {
  const Job job = jobs[j];
  if (job.kind == JobKind::kStaticColumn) return static_cast<double>(spec.pitch_rad.size());
  const engine::TransitionOptions& o = spec.transitions[jobs.cases()[job.index].transition].options;
  const int steps = o.substeps + (o.actuator == model::ActuatorMode::kDelay ? 1 : 0);
  return kTransitionPointCost * o.starts * o.intervals * steps;
}

std::vector<std::size_t> longest_first(const Spec& spec, const JobList& jobs) {
  std::vector<double> cost(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j) cost[j] = expected_cost(spec, jobs, j);
  std::vector<std::size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

std::vector<std::uint32_t> assign_shards(const Spec& spec, const JobList& jobs, std::uint32_t count) {
  std::vector<std::uint32_t> shard(jobs.size(), 0);
  std::vector<double> load(count, 0.0);
  for (std::size_t j : longest_first(spec, jobs)) {
    const auto k = static_cast<std::uint32_t>(std::min_element(load.begin(), load.end()) - load.begin());
    shard[j] = k;
    load[k] += expected_cost(spec, jobs, j);
  }
  return shard;
}

}  // namespace tailsweep::jobs::internal
