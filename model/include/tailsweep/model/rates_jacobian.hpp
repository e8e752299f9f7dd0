// The rigid-body rates of dynamics.hpp with their exact partial
// derivatives, by hand (the aerodynamic part from aero_jacobian.hpp), for a
// vehicle of plain (double) parameters.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "tailsweep/model/aero_jacobian.hpp"
#include "tailsweep/model/dynamics.hpp"
#include "tailsweep/model/propulsion.hpp"

namespace tailsweep::model {

/// Columns of RatesJacobian::d: the state components the rates depend on
/// (not the positions x, z), then the realised thrust and elevon.
enum RatesInput : int {
  kRatesU = 0,
  kRatesW = 1,
  kRatesQ = 2,
  kRatesTheta = 3,
  kRatesThrust = 4,
  kRatesElevon = 5,
  kRatesInputs = 6
};

/// Rates and their derivatives.
struct RatesJacobian {
  State<double> rates;
  /// d rates / d RatesInput, rows in StateIndex order (SI units per SI unit, angles in rad).
  Eigen::Matrix<double, kStateSize, kRatesInputs> d;
};

/// acting_thrust(thrust, limit) (propulsion.hpp: `thrust` clipped to
/// [0, limit], N) with its derivatives in `thrust` and, through the limit
/// (`dlimit_dw`: the limit's derivative in w, N per m/s), in w.
struct ClippedThrust {
  double value, by_thrust, by_w;
};
inline ClippedThrust clipped_thrust(double thrust, double limit, double dlimit_dw) {
  const double value = acting_thrust(thrust, limit);
  if (thrust <= 0.0) return {value, 0.0, 0.0};
  if (thrust >= limit) return {value, 0.0, dlimit_dw};
  return {value, 1.0, 0.0};
}

/// state_rates(v, x, thrust, de, limit) (dynamics.hpp: realised thrust N,
/// elevon rad, the acting thrust clipped to [0, limit]) and its
/// derivatives; `dlimit_dw`: the derivative of `limit` = thrust_limit(v, -w)
/// in w (N per m/s), which the acting thrust follows on the limit.
inline RatesJacobian state_rates_jacobian(const Vehicle& v, const State<double>& x, double thrust, double de,
                                          double limit, double dlimit_dw) {
  const double u = x[kU], w = x[kW], q = x[kQ], th = x[kTheta];
  const auto [t_act, t_by_thrust, t_by_w] = clipped_thrust(thrust, limit, dlimit_dw);
  const AeroJacobian a = aero_loads_jacobian(v, u, w, q, t_act, de);
  const double st = std::sin(th), ct = std::cos(th);
  RatesJacobian r;
  State<double>& d = r.rates;
  d[kU] = a.loads.X_a / v.m - q * w - kGravity * st;
  d[kW] = (a.loads.Z_a - t_act) / v.m + q * u + kGravity * ct;
  d[kQ] = (a.loads.M_a + a.loads.M_q) / v.Iyy;
  d[kX] = u * ct + w * st;
  d[kZ] = -u * st + w * ct;
  d[kTheta] = q;
  // The loads' rows over (u, w, q, realised thrust, elevon), the clip chained in.
  Eigen::Matrix<double, 3, 5> l;
  l.col(0) = a.d.col(kAeroU);
  l.col(1) = a.d.col(kAeroW) + a.d.col(kAeroThrust) * t_by_w;
  l.col(2) = a.d.col(kAeroQ);
  l.col(3) = a.d.col(kAeroThrust) * t_by_thrust;
  l.col(4) = a.d.col(kAeroElevon);
  Eigen::Matrix<double, kStateSize, kRatesInputs>& j = r.d;
  j.setZero();
  j(kU, kRatesU) = l(0, 0) / v.m;
  j(kU, kRatesW) = l(0, 1) / v.m - q;
  j(kU, kRatesQ) = l(0, 2) / v.m - w;
  j(kU, kRatesTheta) = -kGravity * ct;
  j(kU, kRatesThrust) = l(0, 3) / v.m;
  j(kU, kRatesElevon) = l(0, 4) / v.m;
  j(kW, kRatesU) = l(1, 0) / v.m + q;
  j(kW, kRatesW) = (l(1, 1) - t_by_w) / v.m;
  j(kW, kRatesQ) = l(1, 2) / v.m + u;
  j(kW, kRatesTheta) = -kGravity * st;
  j(kW, kRatesThrust) = (l(1, 3) - t_by_thrust) / v.m;
  j(kW, kRatesElevon) = l(1, 4) / v.m;
  j(kQ, kRatesU) = l(2, 0) / v.Iyy;
  j(kQ, kRatesW) = l(2, 1) / v.Iyy;
  j(kQ, kRatesQ) = l(2, 2) / v.Iyy;
  j(kQ, kRatesThrust) = l(2, 3) / v.Iyy;
  j(kQ, kRatesElevon) = l(2, 4) / v.Iyy;
  j(kX, kRatesU) = ct;
  j(kX, kRatesW) = st;
  j(kX, kRatesTheta) = -u * st + w * ct;
  j(kZ, kRatesU) = -st;
  j(kZ, kRatesW) = ct;
  j(kZ, kRatesTheta) = -u * ct - w * st;
  j(kTheta, kRatesQ) = 1.0;
  return r;
}

}  // namespace tailsweep::model
