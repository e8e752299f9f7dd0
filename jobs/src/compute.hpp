// One job computed (private to the jobs layer): a transition case or a
// static column of a spec, the same on every rank and thread; a job that
// throws becomes an error result, never an exception.
#pragma once

#include <vector>

#include "tailsweep/jobs/job_list.hpp"
#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::jobs::internal {

/// Case c of `jobs`, with its sensitivities where the spec asks for them;
/// `vehicles[d]` is design d's vehicle.
outputs::TransitionCase compute_case(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                                     std::size_t c);

/// Column k of `jobs` (every pitch, in order) and why it failed ("" if not).
JournalColumn compute_column(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                             std::size_t k);

}  // namespace tailsweep::jobs::internal
