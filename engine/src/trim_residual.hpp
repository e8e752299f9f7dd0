// The trim residual templated on the scalar (private to the engine).
#pragma once

#include <array>
#include <cmath>

#include "tailsweep/model/aerodynamics.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "tailsweep/model/units.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::engine::internal {

/// What the trim residual needs besides the pitch and the elevon: the
/// acting thrust (N) and the flow (aero_flow).
template <class S>
struct TrimFlow {
  S thrust;
  model::AeroFlow<S> aero;
};

/// What the trim flow keeps at one airspeed and alpha_out: the thrust
/// limit (N) at axial inflow V cos(alpha_out) and the outer flow.
template <class S>
struct TrimAlpha {
  S limit;
  model::OuterFlow<S> outer;
};

/// TrimAlpha for airspeed V (m/s) and alpha_out (rad).
template <class S, class A, class P>
TrimAlpha<S> trim_alpha(const model::BasicVehicle<P>& v, const A& airspeed, const S& alpha) {
  using std::cos;
  using std::sin;
  const S u = S(airspeed * sin(alpha));
  const S w = S(-airspeed * cos(alpha));
  return {model::thrust_limit(v, S(-w)), model::outer_flow(v, u, w)};
}

/// The flow at q = 0 for throttle s in [0, 1] of the limit of `a` (trim_alpha).
template <class S, class P>
TrimFlow<S> trim_flow(const model::BasicVehicle<P>& v, const TrimAlpha<S>& a, const S& throttle) {
  const S thrust = throttle * a.limit;
  return {thrust, model::aero_flow(v, a.outer, thrust)};
}

/// The flow at q = 0 for airspeed V (m/s), alpha_out (rad) and throttle s
/// in [0, 1] of the thrust limit at axial inflow V cos(alpha_out).
template <class S, class A, class P>
TrimFlow<S> trim_flow(const model::BasicVehicle<P>& v, const A& airspeed, const S& alpha, const S& throttle) {
  return trim_flow(v, trim_alpha(v, airspeed, alpha), throttle);
}

/// R = [m u_dot, m w_dot, Iyy q_dot] (N, N, N m) at q = 0 in the flow `f`
/// (trim_flow) for the pitch of sine `sin_pitch` and cosine `cos_pitch`
/// and elevon (rad) (docs/model.md 5).
template <class S, class P>
std::array<S, 3> trim_residual_at(const model::BasicVehicle<P>& v, const TrimFlow<S>& f, double sin_pitch,
                                  double cos_pitch, const S& elevon) {
  const model::AeroLoads<S> a = model::aero_loads(v, f.aero, S(0.0), elevon);
  const P weight = v.m * model::kGravity;
  return {a.X_a - weight * sin_pitch, a.Z_a - f.thrust + weight * cos_pitch, a.M_a};
}

/// R for airspeed V (m/s), pitch (rad), alpha_out (rad), elevon (rad) and
/// throttle s in [0, 1] of the thrust limit at axial inflow V cos(alpha_out).
/// The airspeed is a double or the scalar S (derivatives in V), the
/// vehicle's parameters doubles or S (derivatives in the parameters).
template <class S, class A, class P>
std::array<S, 3> trim_residual_t(const model::BasicVehicle<P>& v, const A& airspeed, double pitch,
                                 const S& alpha, const S& elevon, const S& throttle) {
  return trim_residual_at(v, trim_flow(v, airspeed, alpha, throttle), std::sin(pitch), std::cos(pitch), elevon);
}

}  // namespace tailsweep::engine::internal
