// The `fast` trim method (private to the engine).
#pragma once

#include <span>
#include <vector>

#include "tailsweep/engine/trim.hpp"
#include "trim_deadline.hpp"

namespace tailsweep::engine::internal {

/// See trim_airspeed_column; method `fast`. Pitches not started by
/// `deadline` get time_limit_point().
std::vector<TrimPoint> trim_column_fast(const model::Vehicle& v, double airspeed,
                                        std::span<const double> pitch, const TrimOptions& o, Deadline deadline);

}  // namespace tailsweep::engine::internal
