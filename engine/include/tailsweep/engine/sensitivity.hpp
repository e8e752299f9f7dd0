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

#include <span>

#include "tailsweep/engine/transition.hpp"

namespace tailsweep::engine {

/// Sensitivities of one converged transition to the vehicle parameters
/// `parameters` (indices into model::parameter_table()), each row in that
/// order, per file unit of the parameter; NaN throughout where none are
/// computed (a case not converged, the barrier or hard-terminal variants).
struct TransitionSensitivity {
  /// The active set is stable: first-order conditions hold with
  /// least-squares multipliers, every active constraint carries a multiplier
  /// clearly above zero (strict complementarity), none is weakly active, and
  /// the KKT matrix is regular; the derivatives hold for small changes.
  bool valid = false;
  int active = 0;                     ///< active constraints and bounds at the answer
  std::vector<double> d_objective;    ///< d J* / d p, the objective's units per parameter unit
  std::vector<double> d_t_final;      ///< d t_f / d p, s per parameter unit
  std::vector<double> d_dh_final;     ///< d (h(t_f) - h(0)) / d p, m per parameter unit
  std::vector<double> d_dh_max_loss;  ///< d max_t (h(0) - h(t)) / d p, m per parameter unit
};

/// The sensitivities of the answer `r` of solve_transition(v, o), from the
/// problem's functions at the stored commands (solver-independent): the
/// active set, multipliers by least squares on the stationarity condition,
/// dJ*/dp from the Lagrangian's parameter derivative, and the solution's
/// sensitivity from the KKT system, whose Hessian of the Lagrangian is
/// central differences of the exact gradients (docs/analysis.md, "Design
/// sensitivities"). Parameter partials are central differences of the
/// problem (setup trims included) at the same scaled decision vector.
TransitionSensitivity transition_sensitivity(const model::Vehicle& v, const TransitionOptions& o,
                                             const TransitionResult& r, std::span<const std::size_t> parameters);

}  // namespace tailsweep::engine
