// The aerodynamic loads of aerodynamics.hpp with their exact partial
// derivatives, by hand, for a vehicle of plain (double) parameters: what
// the transition integrator differentiates several hundred times per
// simulation. Forward-mode AD of aero_loads gives the same derivatives
// (tests/model/aero_jacobian_test.cpp) at about twice the cost, since it
// carries every derivative through every operation, while here the flow
// depends on (u, w, thrust) only and the pitch rate and elevon enter
// linearly (docs/solvers.md, "The model's derivatives by hand").
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "tailsweep/model/aerodynamics.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::model {

/// Columns of AeroJacobian::d.
enum AeroInput : int { kAeroU = 0, kAeroW = 1, kAeroQ = 2, kAeroThrust = 3, kAeroElevon = 4, kAeroInputs = 5 };

/// Loads and their derivatives.
struct AeroJacobian {
  AeroLoads<double> loads;
  /// d(X_a, Z_a, M_a + M_q) / d(u, w, q, thrust, de), rows in that order,
  /// columns AeroInput (N per m/s, N per rad/s, N per N, N per rad; N m
  /// per the same for the moment row).
  Eigen::Matrix<double, 3, kAeroInputs> d;
};

namespace internal {

/// A flow quantity's gradient over (u, w, thrust): the only inputs the flow
/// of either region depends on.
using FlowGrad = Eigen::Vector3d;

/// safe_sqrt (scalar.hpp) and its gradient.
inline void sqrt_grad(double x, const FlowGrad& dx, double& r, FlowGrad& dr) {
  if (x <= 0.0) {
    r = 0.0;
    dr.setZero();
    return;
  }
  r = std::sqrt(x);
  dr = dx * (0.5 / r);
}

/// angle_of(a, b) (scalar.hpp) and its gradient.
inline void angle_grad(double a, const FlowGrad& da, double b, const FlowGrad& db, double& r, FlowGrad& dr) {
  if (a == 0.0 && b == 0.0) {
    r = 0.0;
    dr.setZero();
    return;
  }
  r = std::atan2(b, a);
  dr = (a * db - b * da) / (a * a + b * b);
}

/// exp_ratio(x) (scalar.hpp) and its derivative in x (zero where the
/// exponent is clipped).
inline double exp_ratio_slope(double x, double& slope) {
  const double r = exp_ratio(x);
  slope = x < -60.0 ? 0.0 : r * (1.0 - r);
  return r;
}

}  // namespace internal

/// aero_loads(v, u, w, q, thrust, de) (aerodynamics.hpp: body velocities
/// u, w in m/s, pitch rate q in rad/s, acting thrust in N, elevon in rad)
/// and its derivatives.
inline AeroJacobian aero_loads_jacobian(const Vehicle& v, double u, double w, double q, double thrust, double de) {
  using internal::FlowGrad;
  AeroJacobian r;
  AeroLoads<double>& l = r.loads;
  const double u_a = -w, w_a = u;  // chord-axis velocity (eq. 2.1)
  const FlowGrad du_a(0.0, -1.0, 0.0), dw_a(1.0, 0.0, 0.0);

  l.out.speed_sq = u_a * u_a + w_a * w_a;
  const FlowGrad dS_out = 2.0 * u_a * du_a + 2.0 * w_a * dw_a;
  FlowGrad dV_out, da_out;
  internal::sqrt_grad(l.out.speed_sq, dS_out, l.out.speed, dV_out);
  internal::angle_grad(u_a, du_a, w_a, dw_a, l.out.alpha, da_out);

  // Momentum theory (eq. 2.2).
  const double disc_area = std::numbers::pi * v.D * v.D / 4.0;
  const double per_thrust = 0.5 / (2.0 * v.rho * disc_area);
  double root = 0;
  FlowGrad droot;
  internal::sqrt_grad(0.25 * u_a * u_a + (0.5 * thrust) / (2.0 * v.rho * disc_area),
                      0.5 * u_a * du_a + FlowGrad(0.0, 0.0, per_thrust), root, droot);
  const double v_i = -0.5 * u_a + root;
  const FlowGrad dv_i = -0.5 * du_a + droot;
  const double u_in = u_a + 2.0 * v.k_w * v_i;
  const FlowGrad du_in = du_a + 2.0 * v.k_w * dv_i;
  l.in.speed_sq = u_in * u_in + w_a * w_a;
  const FlowGrad dS_in = 2.0 * u_in * du_in + 2.0 * w_a * dw_a;
  FlowGrad dV_in, da_in;
  internal::sqrt_grad(l.in.speed_sq, dS_in, l.in.speed, dV_in);
  internal::angle_grad(u_in, du_in, w_a, dw_a, l.in.alpha, da_in);

  l.X_a = l.Z_a = l.M_a = l.M_q = 0.0;
  // Gradients over (u, w, thrust) of X_a, Z_a and the moment, and the
  // pitch-rate and elevon columns.
  FlowGrad dX = FlowGrad::Zero(), dZ = FlowGrad::Zero(), dM = FlowGrad::Zero();
  double M_by_q = 0, X_by_de = 0, Z_by_de = 0, M_by_de = 0;
  const double area[2] = {(1.0 - v.f_in) * v.S, v.f_in * v.S};
  const RegionFlow<double>* flow[2] = {&l.out, &l.in};
  const double chord_speed[2] = {u_a, u_in};
  const FlowGrad* dchord[2] = {&du_a, &du_in};
  const FlowGrad* dspeed_sq[2] = {&dS_out, &dS_in};
  const FlowGrad* dspeed[2] = {&dV_out, &dV_in};
  const FlowGrad* dalpha[2] = {&da_out, &da_in};
  for (int k = 0; k < 2; ++k) {
    const RegionFlow<double>& f = *flow[k];
    const double alpha = f.alpha;
    const FlowGrad& d_alpha = *dalpha[k];
    const double qa_per_sq = 0.5 * v.rho * area[k];
    const double qbar_area = qa_per_sq * f.speed_sq;
    const FlowGrad dqbar = qa_per_sq * *dspeed_sq[k];
    // Stall blend (eq. 3.1): sigma = 1 - e1 e2.
    double s1 = 0, s2 = 0;
    const double e1 = internal::exp_ratio_slope(-v.M_s * (alpha - v.alpha_0), s1);
    const double e2 = internal::exp_ratio_slope(v.M_s * (alpha + v.alpha_0), s2);
    const double sigma = 1.0 - e1 * e2;
    const FlowGrad dsigma = -(v.M_s * (e1 * s2 - s1 * e2)) * d_alpha;
    double sa = 0, ca = 1;
    FlowGrad dsa = FlowGrad::Zero(), dca = FlowGrad::Zero();
    if (f.speed > 0.0) {
      sa = w_a / f.speed;
      ca = chord_speed[k] / f.speed;
      dsa = (dw_a - sa * *dspeed[k]) / f.speed;
      dca = (*dchord[k] - ca * *dspeed[k]) / f.speed;
    }
    // Lift (eq. 3.2).
    const double sgn = alpha > 0 ? 1.0 : (alpha < 0 ? -1.0 : 0.0);
    const double attached = v.CL0 + v.CLa * alpha;
    const double cl = lift_coefficient_clean(v, alpha, sigma, sa, ca) + v.CLde * de;
    const FlowGrad dcl = (2.0 * sgn * sa * sa * ca - attached) * dsigma + (1.0 - sigma) * v.CLa * d_alpha +
                         (sigma * 2.0 * sgn) * (2.0 * sa * ca * dsa + sa * sa * dca);
    const double lift = qbar_area * cl;
    const FlowGrad dlift = cl * dqbar + qbar_area * dcl;
    const double lift_by_de = qbar_area * v.CLde;
    // Drag (eq. 3.3), the smoothed |alpha| sqrt(alpha^2 + eps^2).
    constexpr double kEps = 1e-3;
    const double smooth = std::sqrt(alpha * alpha + kEps * kEps);
    const double cd = drag_coefficient(v, alpha, sigma, sa);
    const FlowGrad dcd = (v.CD90 * sa * sa - (v.CD0 + v.CDa * smooth)) * dsigma +
                         ((1.0 - sigma) * v.CDa * alpha / smooth) * d_alpha + (sigma * v.CD90 * 2.0 * sa) * dsa;
    const double drag = qbar_area * cd;
    const FlowGrad ddrag = cd * dqbar + qbar_area * dcd;
    // Loads in the body frame (eq. 3.5): X_a += f_za, Z_a -= f_xa.
    l.X_a += -lift * ca - drag * sa;
    l.Z_a -= lift * sa - drag * ca;
    dX += -(ca * dlift + lift * dca + sa * ddrag + drag * dsa);
    dZ -= sa * dlift + lift * dsa - ca * ddrag - drag * dca;
    X_by_de -= lift_by_de * ca;
    Z_by_de -= lift_by_de * sa;
    // Moments.
    const double cm = v.Cm0 + v.Cma * sa + v.Cmde * de;
    l.M_a += qbar_area * v.c * cm;
    dM += (v.c * cm) * dqbar + (qbar_area * v.c * v.Cma) * dsa;
    M_by_de += qbar_area * v.c * v.Cmde;
    const double damping = 0.25 * v.rho * area[k] * v.c * v.c * v.Cmq;
    l.M_q += damping * f.speed * q;
    dM += (damping * q) * *dspeed[k];
    M_by_q += damping * f.speed;
  }
  const FlowGrad* rows[3] = {&dX, &dZ, &dM};
  for (int i = 0; i < 3; ++i) {
    r.d(i, kAeroU) = (*rows[i])(0);
    r.d(i, kAeroW) = (*rows[i])(1);
    r.d(i, kAeroThrust) = (*rows[i])(2);
  }
  r.d.col(kAeroQ) << 0.0, 0.0, M_by_q;
  r.d.col(kAeroElevon) << X_by_de, Z_by_de, M_by_de;
  return r;
}

}  // namespace tailsweep::model
