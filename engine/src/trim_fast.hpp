// The `fast` trim method (private to the engine).
#pragma once

#include <span>
#include <vector>

#include "tailsweep/engine/trim.hpp"
#include "trim_curve.hpp"
#include "trim_deadline.hpp"

namespace tailsweep::engine::internal {

/// See trim_airspeed_column; method `fast`. Pitches not started by
/// `deadline` get time_limit_point().
std::vector<TrimPoint> trim_column_fast(const model::Vehicle& v, double airspeed,
                                        std::span<const double> pitch, const TrimOptions& o, Deadline deadline);

/// trim_column_fast with the trim curve already traced (trace_trim_curve
/// with the options `o`). Its airspeed may differ slightly from `airspeed`
/// (m/s), neither of them or both 0: its crossings then only seed Newton at
/// `airspeed`, which decides as it does on the curve of that airspeed.
std::vector<TrimPoint> trim_column_on_curve(const model::Vehicle& v, double airspeed, const TrimCurve& curve,
                                            std::span<const double> pitch, const TrimOptions& o, Deadline deadline);

}  // namespace tailsweep::engine::internal
