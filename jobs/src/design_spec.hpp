// The design part of a spec (private to the jobs layer): parameter axes
// with `combine`, or `sampling`, checked and turned into a design generator.
#pragma once

#include <cstdint>

#include "json_checks.hpp"
#include "tailsweep/jobs/designs.hpp"

namespace tailsweep::jobs::internal {

/// The generator of the spec `j` (its axes other than airspeed and pitch,
/// `combine`, `sampling`); `base` is the base vehicle the values are
/// checked against, `seed` the spec seed. Throws std::invalid_argument
/// naming the key.
DesignGenerator parse_designs(const Json& j, const model::Vehicle& base, std::uint64_t seed);

}  // namespace tailsweep::jobs::internal
