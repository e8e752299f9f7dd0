// Levenberg-Marquardt with Marquardt scaling; variables at a bound whose
// step points outward are frozen for that step (a one-pass active set).
#include "damped_newton.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace tailsweep::engine::internal {
namespace {

Eigen::Vector3d as_vec(const TrimVariables& x) { return {x.alpha_out, x.elevon, x.throttle}; }
TrimVariables as_vars(const Eigen::Vector3d& x) { return {x[0], x[1], x[2]}; }

struct Eval {
  Eigen::Vector3d r;
  Eigen::Matrix3d jac;
  double J;
};

Eval evaluate(const model::Vehicle& v, double V, double pitch, const Eigen::Vector3d& x) {
  std::array<double, 3> r;
  std::array<std::array<double, 3>, 3> j;
  trim_residual_jacobian(v, V, pitch, as_vars(x), r, j);
  Eval e;
  for (int i = 0; i < 3; ++i) {
    e.r[i] = r[i];
    for (int k = 0; k < 3; ++k) e.jac(i, k) = j[i][k];
  }
  e.J = e.r.squaredNorm();
  return e;
}

}  // namespace

TrimBox trim_box(const TrimOptions& o) {
  return {{-o.alpha_limit_rad, -o.elevon_limit_rad, 0.0}, {o.alpha_limit_rad, o.elevon_limit_rad, 1.0}};
}

TrimVariables clamp_to(const TrimBox& box, TrimVariables x) {
  x.alpha_out = std::clamp(x.alpha_out, box.lower.alpha_out, box.upper.alpha_out);
  x.elevon = std::clamp(x.elevon, box.lower.elevon, box.upper.elevon);
  x.throttle = std::clamp(x.throttle, box.lower.throttle, box.upper.throttle);
  return x;
}

NewtonResult damped_newton(const model::Vehicle& v, double airspeed, double pitch,
                           const TrimBox& box, TrimVariables start, double target,
                           int max_iterations) {
  const Eigen::Vector3d lo = as_vec(box.lower);
  const Eigen::Vector3d hi = as_vec(box.upper);
  Eigen::Vector3d x = as_vec(clamp_to(box, start));
  Eval e = evaluate(v, airspeed, pitch, x);
  NewtonResult out;
  if (!std::isfinite(e.J)) {
    out.x = as_vars(x);
    out.J = e.J;
    out.finite = false;
    return out;
  }
  double lambda = 1e-4;
  int stalled = 0;
  int it = 0;
  while (it < max_iterations && e.J >= target) {
    ++it;
    const Eigen::Matrix3d A = e.jac.transpose() * e.jac;
    const Eigen::Vector3d g = e.jac.transpose() * e.r;
    const double dmax = std::max(A.diagonal().maxCoeff(), 1e-30);
    Eigen::Matrix3d M = A;
    for (int i = 0; i < 3; ++i) M(i, i) += lambda * std::max(A(i, i), 1e-8 * dmax);
    Eigen::Vector3d step = -M.ldlt().solve(g);
    // Freeze variables pinned at a bound with an outward step, then re-solve.
    Eigen::Vector3d g_free = g;
    bool any_frozen = false;
    for (int i = 0; i < 3; ++i) {
      if ((x[i] <= lo[i] && step[i] < 0) || (x[i] >= hi[i] && step[i] > 0)) {
        M.row(i).setZero();
        M.col(i).setZero();
        M(i, i) = 1.0;
        g_free[i] = 0.0;
        any_frozen = true;
      }
    }
    if (any_frozen) step = -M.ldlt().solve(g_free);
    const Eigen::Vector3d x_new = (x + step).cwiseMax(lo).cwiseMin(hi);
    const Eval e_new = evaluate(v, airspeed, pitch, x_new);
    if (std::isfinite(e_new.J) && e_new.J < e.J) {
      const double reduction = (e.J - e_new.J) / e.J;
      stalled = reduction < 1e-3 ? stalled + 1 : 0;
      x = x_new;
      e = e_new;
      lambda = std::max(lambda * 0.2, 1e-12);
      if (stalled >= 3) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e10) break;
    }
  }
  out.x = as_vars(x);
  out.J = e.J;
  out.iterations = it;
  return out;
}

}  // namespace tailsweep::engine::internal
