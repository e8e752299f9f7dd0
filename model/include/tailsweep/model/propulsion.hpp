// Maximum available thrust as a function of axial inflow (docs/model.md
// section 4).
#pragma once

#include <algorithm>
#include <cmath>

#include "tailsweep/model/internal/scalar.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::model {

/// Total thrust limit of both propellers without inflow (u_a <= 0), N: the
/// largest thrust the vehicle ever has. P: the scalar of the parameters.
template <class P>
P static_thrust_limit(const BasicVehicle<P>& v) {
  return internal::value(v.T_cap) < internal::value(v.T_static) ? P(2.0 * v.T_cap) : P(2.0 * v.T_static);
}

/// Total thrust limit of both propellers, N, for axial inflow `u_a` (m/s,
/// along the thrust line, positive into the disc):
/// 2 min(T_cap, max(0, T_static (1 - (max(u_a, 0) / V_zero)^p_T))).
/// The parameters' scalar P is double or S.
template <class S, class P>
S thrust_limit(const BasicVehicle<P>& v, const S& u_a) {
  if (internal::value(u_a) <= 0.0) return S(static_thrust_limit(v));
  const S t = v.T_static * (S(1.0) - internal::power(S(u_a / v.V_zero), v.p_T));
  if (internal::value(t) >= internal::value(v.T_cap)) return S(2.0 * v.T_cap);
  if (internal::value(t) <= 0.0) return S(0.0);
  return S(2.0 * t);
}

/// A lower bound of thrust_limit(v, u_a) (N, inflow `u_a` in m/s) without
/// its power, for callers that need the limit only where a thrust reaches
/// it. With x = u_a / V_zero in [0, 1], x^p <= x (1 - (p - 1)(1 - x)) for
/// 1 <= p <= 2 (x^(p-1) is concave, below its tangent at x = 1) and x^p <= x
/// for p >= 2; for p < 1 the bound is 0. The bound is lowered by 1e-9 of
/// T_static, far above the rounding of either side, so that a thrust below
/// it lies below the computed limit too.
inline double thrust_limit_floor(const Vehicle& v, double u_a) {
  if (u_a <= 0.0) return static_thrust_limit(v);
  if (v.p_T < 1.0) return 0.0;
  const double x = u_a / v.V_zero;
  const double power_above = v.p_T <= 2.0 ? x * (1.0 - (v.p_T - 1.0) * (1.0 - x)) : x;
  const double t = v.T_static * (1.0 - power_above) - 1e-9 * v.T_static;
  return t <= 0.0 ? 0.0 : 2.0 * std::min(v.T_cap, t);
}

/// `thrust` clipped to [0, limit] (N): what acts on the vehicle.
template <class S>
S acting_thrust(const S& thrust, const S& limit) {
  if (internal::value(thrust) <= 0.0) return S(0.0);
  if (internal::value(thrust) >= internal::value(limit)) return limit;
  return thrust;
}

}  // namespace tailsweep::model
