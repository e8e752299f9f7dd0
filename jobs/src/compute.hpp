// One job computed (private to the jobs layer): a transition case or a
// static column of a spec, the same on every rank and thread; a job that
// throws becomes an error result, never an exception.
#pragma once

#include <optional>
#include <vector>

#include "tailsweep/engine/transition.hpp"

#include "tailsweep/jobs/job_list.hpp"
#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::jobs::internal {

/// Case c of `jobs` from its own starts (no sensitivities); `vehicles[d]`
/// is design d's vehicle. `setup` receives the case's set-up (none where
/// it fails: the result says why), for its seeded re-solves.
outputs::TransitionCase compute_case(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                                     std::size_t c, std::optional<engine::TransitionSetup>& setup);

/// Case c, computed so far as `own`, re-solved from the converged answers
/// of its siblings and neighbours in `group` (by position in
/// jobs.groups()[jobs.group_of(c)]) that `fresh` marks (same positions);
/// `own` itself where none is. `setup`: the case's set-up from compute_case.
outputs::TransitionCase seed_case(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                                  std::size_t c, outputs::TransitionCase own,
                                  const std::vector<outputs::TransitionCase>& group, const std::vector<char>& fresh,
                                  const engine::TransitionSetup& setup);

/// Seed group g of `jobs`, in the order of its cases: every case by
/// compute_case, then phases of seed_case from the converged answers the
/// phase before changed (all in the first), until one changes none or
/// after 8 (cases in parallel on the calling arena; the same results on
/// any thread count), each with its sensitivities of its final answer
/// where the spec asks.
std::vector<outputs::TransitionCase> compute_group(const Spec& spec, const JobList& jobs,
                                                   const std::vector<model::Vehicle>& vehicles, std::size_t g);

/// Column k of `jobs` (every pitch, in order) and why it failed ("" if not).
JournalColumn compute_column(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                             std::size_t k);

}  // namespace tailsweep::jobs::internal
