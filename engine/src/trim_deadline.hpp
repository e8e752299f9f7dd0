// The wall-time limit of a static job (private to the engine): a deadline
// checked between pitches, and the point a pitch not reached in time gets.
#pragma once

#include <chrono>
#include <limits>

#include "tailsweep/engine/trim.hpp"

namespace tailsweep::engine::internal {

using Deadline = std::chrono::steady_clock::time_point;

/// `seconds` (> 0) from now.
inline Deadline deadline_after(double seconds) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

inline bool passed(Deadline d) { return std::chrono::steady_clock::now() >= d; }

/// A pitch the job did not reach: status time_limit, every value NaN.
inline TrimPoint time_limit_point() {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  TrimPoint p;
  p.alpha_out = p.alpha_in = p.elevon = p.thrust = p.flight_path = p.residual = nan;
  p.status = TrimStatus::kTimeLimit;
  return p;
}

}  // namespace tailsweep::engine::internal
