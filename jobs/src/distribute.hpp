// Rank 0's side of a run over MPI ranks (private to the jobs layer; see
// tailsweep/jobs/mpi.hpp).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace tailsweep::jobs::internal {

/// A result that arrived from another rank: job index, whether it is a
/// transition (else a static column), its record payload (journal encoding).
using ReceiveResult = std::function<void(std::size_t job, bool transition, std::string_view payload)>;

/// Sends the spec (as written and resolved) to every other rank, then
/// hands out `order` (the job indices to run, in that order): chunks to
/// the ranks that ask, one job at a time to `compute_local` on `threads`
/// threads of this rank; results of the other ranks go to `receive` on
/// the calling thread. Returns when every job was handed out and every rank
/// sent its results, or, after `stop`, once the chunks in flight are back.
void distribute_jobs(const std::string& spec_source, const std::string& spec_resolved,
                     const std::vector<std::size_t>& order, int threads,
                     const std::function<void(std::size_t)>& compute_local, const ReceiveResult& receive,
                     const std::atomic<bool>* stop);

}  // namespace tailsweep::jobs::internal
