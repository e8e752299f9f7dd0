// Shards of a spec's jobs (private to the jobs layer): a deterministic
// split into parts of about equal expected cost, the longest jobs first.
#pragma once

#include <cstdint>
#include <vector>

#include "tailsweep/jobs/job_list.hpp"

namespace tailsweep::jobs::internal {

/// Expected cost of job j as scheduled, in units of one static trim
/// point: a static column its pitch count; the first case of a seed group
/// the whole group's, kTransitionPointCost per start (its own and its
/// seeded re-solves), interval and sub-step of each case (a measured order
/// of magnitude, docs/cluster.md); the group's other cases 0.
double expected_cost(const Spec& spec, const JobList& jobs, std::size_t j);
inline constexpr double kTransitionPointCost = 50.0;

/// The scheduled jobs (JobList::scheduled) in order of decreasing expected
/// cost (ties: job order).
std::vector<std::size_t> longest_first(const Spec& spec, const JobList& jobs);

/// The shard (0 .. count-1) of every job: the scheduled ones longest
/// first, each to the shard with the least expected cost so far (ties: the
/// lowest shard); every case in the shard of its seed group's first case.
std::vector<std::uint32_t> assign_shards(const Spec& spec, const JobList& jobs, std::uint32_t count);

}  // namespace tailsweep::jobs::internal
