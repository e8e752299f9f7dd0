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

/// `thrust` clipped to [0, limit] (N): what acts on the vehicle.
template <class S>
S acting_thrust(const S& thrust, const S& limit) {
  if (internal::value(thrust) <= 0.0) return S(0.0);
  if (internal::value(thrust) >= internal::value(limit)) return limit;
  return thrust;
}

}  // namespace tailsweep::model
