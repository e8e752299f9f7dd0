// Shards of a spec's jobs (shards.hpp).
#include "shards.hpp"

#include <algorithm>

#include "tailsweep/model/actuators.hpp"

namespace tailsweep::jobs::internal {
namespace {

double case_cost(const Spec& spec, const JobList& jobs, std::size_t c) {
  const TransitionCaseSpec& cs = spec.transitions[jobs.cases()[c].transition];
  const engine::TransitionOptions& o = cs.options;
  const int steps = o.substeps + (o.actuator == model::ActuatorMode::kDelay ? 1 : 0);
  const auto starts = static_cast<double>(o.starts) + static_cast<double>(cs.siblings.size() + cs.neighbours.size());
  return kTransitionPointCost * starts * o.intervals * steps;
}

}  // namespace

double expected_cost(const Spec& spec, const JobList& jobs, std::size_t j) {
  const Job job = jobs[j];
  if (job.kind == JobKind::kStaticColumn) return static_cast<double>(spec.pitch_rad.size());
  if (!jobs.scheduled(j)) return 0.0;
  double cost = 0.0;
  for (std::size_t c : jobs.groups()[jobs.group_of(job.index)]) cost += case_cost(spec, jobs, c);
  return cost;
}

std::vector<std::size_t> longest_first(const Spec& spec, const JobList& jobs) {
  std::vector<double> cost(jobs.size());
  std::vector<std::size_t> order;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    cost[j] = expected_cost(spec, jobs, j);
    if (jobs.scheduled(j)) order.push_back(j);
  }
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
  for (std::size_t c = 0; c < jobs.cases().size(); ++c)
    shard[jobs.case_job(c)] = shard[jobs.case_job(jobs.groups()[jobs.group_of(c)].front())];
  return shard;
}

}  // namespace tailsweep::jobs::internal
