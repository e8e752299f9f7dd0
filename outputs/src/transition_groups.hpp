// The /transitions and /messages groups of the sweep file (private to the
// outputs layer): one row per transition case, written at finish().
#pragma once

#include <hdf5.h>

#include <optional>
#include <vector>

#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::outputs::internal {

/// Creates /messages under `file` from the distinct non-empty messages of
/// `cases` (in order of first appearance by case index), then fills the
/// (empty) /transitions `group`: one [case] variable per column, message_id
/// (-1: none) and the [case, interval] commands (degree, N). Cases never
/// submitted (nullopt) get the fill values; job_id[k] is the identity of
/// case k's job ("" unknown).
void write_transition_rows(hid_t file, hid_t group,
                           const std::vector<std::optional<TransitionCase>>& cases,
                           std::span<const std::string> job_ids);

}  // namespace tailsweep::outputs::internal
