// Design sensitivities of the static corridor (docs/analysis.md,
// "Design sensitivities"): derivatives of the interval ends with respect to
// every vehicle parameter, by the implicit function theorem on the system
// that locates each end, with exact (forward-mode AD) derivatives of the
// trim residual in the airspeed, the trim variables and the parameters.
#pragma once

#include <array>

#include "tailsweep/engine/corridor.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::engine {

/// d(end airspeed) / d(parameter) for every parameter of
/// model::parameter_table(), in table order, in m s-1 per file unit of the
/// parameter (per degree for alpha_0). An end with a bound active: the trim
/// equations R(V, y; p) = 0 with that variable held at its bound, solved
/// for V and the two free variables. A fold: dV/dp = -w' R_p / (w' R_V)
/// with w the left null vector of dR/dy. NaN for every parameter where the
/// end is kUnresolved or its system is singular.
std::array<double, model::kParameterCount> end_sensitivity(const model::Vehicle& v, double pitch_rad,
                                                           const EndPoint& end);

/// d(trim variables) / d(parameter) at a trim R(y; p) = 0 of airspeed V
/// (m/s) and pitch (rad), and the total thrust's derivative: rows
/// alpha_out (rad), elevon (rad), thrust (N), per file unit of each
/// parameter. NaN where dR/dy is singular.
std::array<std::array<double, model::kParameterCount>, 3> trim_sensitivity(const model::Vehicle& v,
                                                                           double airspeed_mps, double pitch_rad,
                                                                           const TrimVariables& trim);

}  // namespace tailsweep::engine
