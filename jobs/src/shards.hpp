// Shards of a spec's jobs (private to the jobs layer): a deterministic
// split into parts of about equal expected cost, the longest jobs first.
#pragma once

#include <cstdint>
#include <vector>

#include "tailsweep/jobs/job_list.hpp"

namespace tailsweep::jobs::internal {

/// Expected cost of job j, in units of one static trim point: a static
/// column its pitch count, a transition case kTransitionPointCost per
/// start, interval and sub-step (a measured order of magnitude,
/// docs/cluster.md).
double expected_cost(const Spec& spec, const JobList& jobs, std::size_t j);
inline constexpr double kTransitionPointCost = 50.0;

/// The jobs in order of decreasing expected cost (ties: job order).
std::vector<std::size_t> longest_first(const Spec& spec, const JobList& jobs);

/// The shard (0 .. count-1) of every job: longest first, each to the
/// shard with the least expected cost so far (ties: the lowest shard).
std::vector<std::uint32_t> assign_shards(const Spec& spec, const JobList& jobs, std::uint32_t count);

}  // namespace tailsweep::jobs::internal
