// The /sensitivities group of the sweep file (private to the outputs layer):
// design sensitivities per vehicle parameter.
#pragma once

#include <hdf5.h>

#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::outputs::internal {

/// Throws std::invalid_argument unless `s` has one unit per parameter and
/// derivative arrays of whole rows of parameters, as many rows each.
void validate_sensitivities(const Sensitivities& s);

/// Creates /sensitivities under `file`: the parameter and interval
/// coordinates, parameter_units, d_interval_lo and d_interval_hi.
void write_sensitivities(hid_t file, const Sensitivities& s);

}  // namespace tailsweep::outputs::internal
