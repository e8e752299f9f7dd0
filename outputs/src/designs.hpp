// The /designs group of the sweep file: one [design] variable per varied
// vehicle parameter (private to the outputs layer).
#pragma once

#include <hdf5.h>

#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::outputs::internal {

/// Throws std::invalid_argument unless `designs` has 1..2^31-1 designs and
/// one uniquely and validly named column of `count` values per parameter.
void validate_designs(const DesignTable& designs);

/// Creates /designs under `file`: the design coordinate, design_id and one
/// variable per parameter in its units.
void write_designs(hid_t file, const DesignTable& designs);

}  // namespace tailsweep::outputs::internal
