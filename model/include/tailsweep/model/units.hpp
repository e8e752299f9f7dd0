// The one place where degrees become radians and back. Angles are radians
// everywhere inside the program; degrees appear only in files, specs, the
// command line and plots.
#pragma once

#include <numbers>

namespace tailsweep::model {

inline constexpr double kGravity = 9.80665;  ///< standard gravity, m/s^2

constexpr double deg_to_rad(double deg) { return deg * (std::numbers::pi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / std::numbers::pi); }

}  // namespace tailsweep::model
