// Exact partial derivatives of the trim residual (private to the engine):
// one forward-mode AD evaluation with derivative slots for (alpha_out,
// elevon, throttle, V) and every vehicle parameter, for the implicit
// function theorem on the trim equations (corridor ends, grid derivatives,
// the transition set-up's trims).
#pragma once

#include <Eigen/Core>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/autodiff.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::engine::internal {

inline constexpr int kTrimSlots = 4 + model::kParameterCount;  // alpha_out, elevon, throttle, V, the parameters
using TrimAd = model::Dual<kTrimSlots>;

/// dR/d(alpha_out, elevon, throttle, V) and dR/dp (per struct unit of each
/// parameter of model::parameter_table()) of R = trim_residual at a point.
struct TrimPartials {
  Eigen::Matrix<double, 3, 4> state;
  Eigen::Matrix<double, 3, model::kParameterCount> parameters;
};

/// The vehicle and the trim variables as AD scalars, seeded in their slots.
struct TrimSeeded {
  model::BasicVehicle<TrimAd> vehicle;
  TrimAd alpha, elevon, throttle, airspeed;
};

TrimSeeded trim_seeded(const model::Vehicle& v, double airspeed_mps, const TrimVariables& x);

/// The partials at airspeed (m/s), pitch (rad) and trim variables x.
TrimPartials trim_partials(const model::Vehicle& v, double airspeed_mps, double pitch_rad, const TrimVariables& x);

/// The total thrust T = s T_max(V cos alpha_out; p) with its derivatives in
/// the slots of trim_seeded (N per unit).
TrimAd trim_thrust(const TrimSeeded& s);

}  // namespace tailsweep::engine::internal
