// Aerodynamics of the washed and unwashed wing regions (docs/model.md
// sections 2 and 3). Templated on the scalar so that solvers can take exact
// derivatives with forward-mode AD. Body frame: x_b, z_b as in docs/model.md
// section 1; the aerodynamic frame has chord axis x_a = -z_b, normal z_a = x_b.
#pragma once

#include <array>
#include <cmath>
#include <numbers>

#include "tailsweep/model/internal/scalar.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::model {

/// Stall blending factor sigma(a) (eq. 3.1), 0 in attached flow, 1 when
/// fully stalled. `alpha` in rad.
template <class S, class P>
S stall_blend(const BasicVehicle<P>& v, const S& alpha) {
  using internal::exp_ratio;
  // sigma = 1 - [e1/(1+e1)] [e2/(1+e2)], e1 = exp(-M(a-a0)), e2 = exp(M(a+a0))
  return S(1.0) - exp_ratio(S(-v.M_s * (alpha - v.alpha_0))) *
                      exp_ratio(S(v.M_s * (alpha + v.alpha_0)));
}

/// Lift coefficient without the elevon term (eq. 3.2); `alpha` in rad, `sa`
/// and `ca` its sine and cosine (computed once by a caller that needs them
/// too).
template <class S, class P>
S lift_coefficient_clean(const BasicVehicle<P>& v, const S& alpha, const S& sigma, const S& sa, const S& ca) {
  const double sgn = internal::value(alpha) > 0 ? 1.0 : (internal::value(alpha) < 0 ? -1.0 : 0.0);
  return (S(1.0) - sigma) * (v.CL0 + v.CLa * alpha) + sigma * (2.0 * sgn) * sa * sa * ca;
}

/// Lift coefficient without the elevon term (eq. 3.2); `alpha` in rad.
template <class S, class P>
S lift_coefficient_clean(const BasicVehicle<P>& v, const S& alpha, const S& sigma) {
  using std::cos;
  using std::sin;
  return lift_coefficient_clean(v, alpha, sigma, S(sin(alpha)), S(cos(alpha)));
}

/// Drag coefficient (eq. 3.3) with the smoothed |alpha| (eps = 1e-3 rad);
/// `alpha` in rad, `sa` its sine.
template <class S, class P>
S drag_coefficient(const BasicVehicle<P>& v, const S& alpha, const S& sigma, const S& sa) {
  using std::sqrt;
  constexpr double kEps = 1e-3;
  return (S(1.0) - sigma) * (v.CD0 + v.CDa * S(sqrt(alpha * alpha + kEps * kEps))) +
         sigma * v.CD90 * sa * sa;
}

/// Drag coefficient (eq. 3.3) with the smoothed |alpha| (eps = 1e-3 rad).
template <class S, class P>
S drag_coefficient(const BasicVehicle<P>& v, const S& alpha, const S& sigma) {
  using std::sin;
  return drag_coefficient(v, alpha, sigma, S(sin(alpha)));
}

/// Flow seen by one wing region: angle of attack (rad), speed (m/s) and its
/// square (m^2/s^2, kept separately so dynamic pressure stays smooth at rest).
template <class S>
struct RegionFlow {
  S alpha;
  S speed;
  S speed_sq;
};

/// Aerodynamic loads on the vehicle in the body frame plus the flow angles.
template <class S>
struct AeroLoads {
  S X_a;   ///< body x force, N
  S Z_a;   ///< body z force, N
  S M_a;   ///< pitching moment without damping, N m
  S M_q;   ///< pitch-damping moment, N m
  RegionFlow<S> out;  ///< flow outside the slipstream (free stream)
  RegionFlow<S> in;   ///< flow in the slipstream
};

/// One wing region's terms that depend on the flow alone: its loads but
/// for the elevon and pitch-rate terms.
template <class S>
struct RegionTerms {
  S qbar_area;  ///< dynamic pressure times the region's area, N
  S sa, ca;     ///< sine and cosine of the region's angle of attack
  S cl_clean;   ///< lift coefficient without the elevon term
  S cd;         ///< drag coefficient
};

/// The flow of both regions (out, in) and their terms.
template <class S>
struct AeroFlow {
  RegionFlow<S> out, in;
  std::array<RegionTerms<S>, 2> terms;  ///< outside, then in the slipstream
};

/// The flow outside the slipstream, which the thrust does not change, and
/// the chord-axis velocity (m/s, eq. 2.1).
template <class S>
struct OuterFlow {
  S u_a, w_a;
  RegionFlow<S> out;
  RegionTerms<S> terms;
};

namespace internal {

/// The terms of region k (0 outside, 1 in the slipstream) of flow f with
/// chord-axis speed `chord_speed` and normal speed w_a.
template <class S, class P>
RegionTerms<S> region_terms(const BasicVehicle<P>& v, int k, const RegionFlow<S>& f, const S& chord_speed,
                            const S& w_a) {
  const P area = k == 0 ? P((1.0 - v.f_in) * v.S) : P(v.f_in * v.S);
  RegionTerms<S> t;
  t.qbar_area = (0.5 * v.rho * area) * f.speed_sq;
  const S sigma = stall_blend(v, f.alpha);
  // sin and cos of alpha = atan2(w_a, u) from the velocity itself (no
  // flow: alpha = 0).
  const bool flow_k = internal::value(f.speed) > 0.0;
  t.sa = flow_k ? S(w_a / f.speed) : S(0.0);
  t.ca = flow_k ? S(chord_speed / f.speed) : S(1.0);
  t.cl_clean = lift_coefficient_clean(v, f.alpha, sigma, t.sa, t.ca);
  t.cd = drag_coefficient(v, f.alpha, sigma, t.sa);
  return t;
}

}  // namespace internal

/// The flow outside the slipstream for body velocities u, w (m/s).
template <class S, class P>
OuterFlow<S> outer_flow(const BasicVehicle<P>& v, const S& u, const S& w) {
  OuterFlow<S> o;
  o.u_a = -w;  // chord-axis velocity (eq. 2.1)
  o.w_a = u;
  o.out.speed_sq = o.u_a * o.u_a + o.w_a * o.w_a;
  o.out.speed = internal::safe_sqrt(o.out.speed_sq);
  o.out.alpha = internal::angle_of(o.u_a, o.w_a);
  o.terms = internal::region_terms(v, 0, o.out, o.u_a, o.w_a);
  return o;
}

/// The flow of both regions for the outer flow `o` (outer_flow) and acting
/// total thrust `thrust` (N, both propellers, >= 0): what the loads need
/// besides the pitch rate and the elevon.
template <class S, class P>
AeroFlow<S> aero_flow(const BasicVehicle<P>& v, const OuterFlow<S>& o, const S& thrust) {
  using internal::safe_sqrt;
  AeroFlow<S> r;
  r.out = o.out;
  r.terms[0] = o.terms;
  // Momentum theory, each propeller T/2 on disc area pi D^2 / 4 (eq. 2.2).
  const P disc_area = std::numbers::pi * v.D * v.D / 4.0;
  const S v_i = -0.5 * o.u_a + safe_sqrt(S(0.25 * o.u_a * o.u_a + (0.5 * thrust) / (2.0 * v.rho * disc_area)));
  const S u_in = o.u_a + 2.0 * v.k_w * v_i;
  r.in.speed_sq = u_in * u_in + o.w_a * o.w_a;
  r.in.speed = safe_sqrt(r.in.speed_sq);
  r.in.alpha = internal::angle_of(u_in, o.w_a);
  r.terms[1] = internal::region_terms(v, 1, r.in, u_in, o.w_a);
  return r;
}

/// The flow for body velocities u, w (m/s) and acting total thrust
/// `thrust` (N): aero_flow of outer_flow (a caller that varies only the
/// pitch rate and elevon computes it once; one that varies only the thrust
/// keeps the outer flow).
template <class S, class P>
AeroFlow<S> aero_flow(const BasicVehicle<P>& v, const S& u, const S& w, const S& thrust) {
  return aero_flow(v, outer_flow(v, u, w), thrust);
}

/// Loads for the flow `f` (aero_flow), pitch rate q (rad/s) and elevon
/// `de` (rad).
template <class S, class P>
AeroLoads<S> aero_loads(const BasicVehicle<P>& v, const AeroFlow<S>& f, const S& q, const S& de) {
  AeroLoads<S> r;
  r.out = f.out;
  r.in = f.in;
  r.X_a = S(0.0);
  r.Z_a = S(0.0);
  r.M_a = S(0.0);
  r.M_q = S(0.0);
  const P area[2] = {(1.0 - v.f_in) * v.S, v.f_in * v.S};
  const RegionFlow<S>* flow[2] = {&f.out, &f.in};
  for (int k = 0; k < 2; ++k) {
    const RegionTerms<S>& t = f.terms[k];
    const S lift = t.qbar_area * (t.cl_clean + v.CLde * de);
    const S drag = t.qbar_area * t.cd;
    const S f_xa = lift * t.sa - drag * t.ca;   // eq. 3.5
    const S f_za = -lift * t.ca - drag * t.sa;
    r.X_a += f_za;
    r.Z_a -= f_xa;
    r.M_a += t.qbar_area * v.c * (v.Cm0 + v.Cma * t.sa + v.Cmde * de);
    r.M_q += (0.25 * v.rho * area[k] * v.c * v.c * v.Cmq) * flow[k]->speed * q;
  }
  return r;
}

/// Loads for body velocities u, w (m/s), pitch rate q (rad/s), acting total
/// thrust `thrust` (N, both propellers, >= 0) and elevon `de` (rad).
template <class S, class P>
AeroLoads<S> aero_loads(const BasicVehicle<P>& v, const S& u, const S& w, const S& q, const S& thrust,
                        const S& de) {
  return aero_loads(v, aero_flow(v, u, w, thrust), q, de);
}

}  // namespace tailsweep::model
