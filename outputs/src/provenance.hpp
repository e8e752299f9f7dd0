// The /provenance group and the root attributes of the sweep file, written
// from the RunInfo at finish() (private to the outputs layer).
#pragma once

#include <hdf5.h>

#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::outputs::internal {

/// Throws std::invalid_argument unless every job status of `info` can name
/// a variable (non-empty, without '/').
void validate_run_info(const RunInfo& info);

/// Fills the (empty) /provenance `group`: texts, thread and rank counts,
/// start and end, wall time (s) and one jobs_<status> count per status.
void write_provenance(hid_t group, const RunInfo& info);

/// Sets the root attributes of `file`: Conventions, featureType (when it
/// has trajectories), title, source, references, history, format_version,
/// created, seed, run_status.
void write_root_attributes(hid_t file, const RunInfo& info, bool has_trajectories);

}  // namespace tailsweep::outputs::internal
