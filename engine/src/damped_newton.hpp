// Box-bounded damped Newton (Levenberg-Marquardt) on the 3 trim residuals
// with the exact Jacobian (private to the engine).
#pragma once

#include "tailsweep/engine/trim.hpp"

namespace tailsweep::engine::internal {

/// Box of the trim variables (rad, rad, -).
struct TrimBox {
  TrimVariables lower;
  TrimVariables upper;
};

TrimBox trim_box(const TrimOptions& o);
TrimVariables clamp_to(const TrimBox& box, TrimVariables x);

struct NewtonResult {
  TrimVariables x;
  double J = 0;        ///< |R|^2 at x, N^2
  int iterations = 0;  ///< accepted or rejected steps taken
  bool finite = true;  ///< false if a residual was NaN or inf
};

/// Minimises J = |R|^2 inside the box from `start`. Stops when J < `target`,
/// after `max_iterations`, or when the reduction stalls (then x is a local
/// minimum of J in the box, which is how infeasible points get their J).
NewtonResult damped_newton(const model::Vehicle& v, double airspeed, double pitch,
                           const TrimBox& box, TrimVariables start, double target,
                           int max_iterations);

}  // namespace tailsweep::engine::internal
