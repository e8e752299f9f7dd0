// Rigid-body rates of the longitudinal 3-DOF model (docs/model.md section 1).
// State X = [u, w, q, x, z, theta]: body velocities (m/s), pitch rate (rad/s),
// inertial position (m, z down) and pitch (rad, 0 = hover, -pi/2 = level).
#pragma once

#include <array>
#include <cmath>

#include "tailsweep/model/aerodynamics.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "tailsweep/model/units.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::model {

enum StateIndex : int { kU = 0, kW = 1, kQ = 2, kX = 3, kZ = 4, kTheta = 5, kStateSize = 6 };

template <class S>
using State = std::array<S, kStateSize>;

/// Time derivative of the state for realised thrust `thrust` (N, total; the
/// thrust that acts is clipped to [0, limit]) and elevon `de` (rad), with
/// `limit` = thrust_limit(v, -w) (N) given by a caller that needs it too.
/// P: the scalar of the vehicle's parameters (double, or S).
template <class S, class P>
State<S> state_rates(const BasicVehicle<P>& v, const State<S>& x, const S& thrust, const S& de, const S& limit) {
  using std::cos;
  using std::sin;
  const S& u = x[kU];
  const S& w = x[kW];
  const S& q = x[kQ];
  const S& th = x[kTheta];
  const S t_act = acting_thrust(thrust, limit);
  const AeroLoads<S> a = aero_loads(v, u, w, q, t_act, de);
  const S st = sin(th);
  const S ct = cos(th);
  State<S> d;
  d[kU] = a.X_a / v.m - q * w - kGravity * st;
  d[kW] = (a.Z_a - t_act) / v.m + q * u + kGravity * ct;
  d[kQ] = (a.M_a + a.M_q) / v.Iyy;
  d[kX] = u * ct + w * st;
  d[kZ] = -u * st + w * ct;
  d[kTheta] = q;
  return d;
}

/// Time derivative of the state for realised thrust `thrust` (N, total; the
/// thrust that acts is clipped to [0, thrust_limit]) and elevon `de` (rad).
/// P: the scalar of the vehicle's parameters (double, or S).
template <class S, class P>
State<S> state_rates(const BasicVehicle<P>& v, const State<S>& x, const S& thrust, const S& de) {
  return state_rates(v, x, thrust, de, thrust_limit(v, S(-x[kW])));
}

}  // namespace tailsweep::model
