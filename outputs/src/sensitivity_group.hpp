// The /sensitivities group of the sweep file (private to the outputs layer):
// design sensitivities per vehicle parameter.
#pragma once

#include <hdf5.h>

#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::outputs::internal {

/// Throws std::invalid_argument unless `s` has one unit per parameter,
/// derivative arrays of whole rows of parameters, as many rows each, and
/// Sobol arrays of their outputs' and parameters' sizes.
void validate_sensitivities(const Sensitivities& s);

/// Creates /sensitivities under `file`: the parameter, interval and case
/// coordinates, parameter_units, the derivatives, and the Sobol indices with
/// their coordinates (zero-length without a Saltelli design).
void write_sensitivities(hid_t file, const Sensitivities& s);

}  // namespace tailsweep::outputs::internal
