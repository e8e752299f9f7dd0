// Job identity: a 128-bit hash of everything that determines a job's
// result (the complete vehicle of its design, the job kind, every
// result-changing option, the engine's result version), never its index in
// the sweep, wall-time limits or thread counts. Two jobs with the same
// identity compute the same result bit for bit, which is what run --reuse,
// shards and merge rely on (docs/cluster.md). A seeded transition case
// (docs/model.md section 6) depends on its whole seed group: its identity
// also holds every member's inputs, the seeding and its links in the group,
// so that a case is reused only where its group is unchanged.
#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <vector>

#include "tailsweep/jobs/job_list.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace tailsweep::jobs {

/// A 128-bit job identity.
struct JobId {
  std::uint64_t hi = 0, lo = 0;
  /// 32 lower-case hex digits, hi first.
  std::string hex() const;
  auto operator<=>(const JobId&) const = default;
};

/// The identity of job j (< jobs.size()) of `spec`.
JobId job_id(const Spec& spec, const JobList& jobs, std::size_t j);

/// The identities of every job of `spec`, in job order.
std::vector<JobId> job_ids(const Spec& spec, const JobList& jobs);

/// FNV-1a 128 (the FNV reference's 128-bit parameters) of `bytes`.
JobId fnv1a_128(std::string_view bytes);

}  // namespace tailsweep::jobs
