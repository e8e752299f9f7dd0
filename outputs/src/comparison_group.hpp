// The /comparison group of the sweep file (private to the outputs layer):
// static versus dynamic, one row per transition case.
#pragma once

#include <hdf5.h>

#include <optional>
#include <vector>

#include "tailsweep/engine/comparison.hpp"

namespace tailsweep::outputs::internal {

/// Creates /comparison under `file` with dimension `case` and, per case,
/// start_inside, end_inside (flags), outside_fraction, end_distance and
/// max_distance (m/s). Cases without a comparison get the fill values.
void write_comparison(hid_t file, const std::vector<std::optional<engine::Comparison>>& rows);

}  // namespace tailsweep::outputs::internal
