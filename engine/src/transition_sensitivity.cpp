// Sensitivities of a converged transition to the vehicle parameters
// (sensitivity.hpp), from the problem's functions at the stored answer.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include <Eigen/Dense>

#include "tailsweep/engine/sensitivity.hpp"
#include "tailsweep/model/parameter_ad.hpp"
#include "setup_sensitivity.hpp"
#include "transition_problem.hpp"

namespace tailsweep::engine {
namespace {

using internal::Evaluation;
using internal::Problem;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kActive = 1e-6;     // scaled constraint value above which a path constraint is active
constexpr double kAtBound = 1e-8;    // scaled units: a variable this close to a bound sits on it (as optimality_measure)
constexpr double kParameterStep = 1e-7;  // relative step of the parameter partials (see docs/analysis.md)
constexpr double kWeak = 1e-9;       // scaled: a candidate this close to its constraint without a multiplier is weakly active
constexpr double kStays = 1e-6;      // relative first-order motion below which a weakly active row stays on its constraint
constexpr double kStrict = 1e-7;     // multipliers below this (relative to max(1, |J|)) are not strictly active

/// A problem for a vehicle it owns (Problem keeps a pointer to its vehicle).
struct OwnedProblem {
  std::unique_ptr<model::Vehicle> vehicle;
  std::unique_ptr<Problem> problem;
};

OwnedProblem make_problem(const model::Vehicle& v, const TransitionOptions& o, TransitionSetup setup) {
  OwnedProblem p{std::make_unique<model::Vehicle>(v), nullptr};
  p.problem = std::make_unique<Problem>(*p.vehicle, o, std::move(setup));
  return p;
}

/// min |C l - d| over l >= 0 (Lawson and Hanson's active-set method).
VectorXd nonnegative_least_squares(const MatrixXd& c, const VectorXd& d) {
  const Eigen::Index m = c.cols();
  VectorXd l = VectorXd::Zero(m);
  std::vector<bool> in(static_cast<std::size_t>(m), false);
  const double tol = 1e-12 * std::max(1.0, c.norm() * d.norm());
  for (int outer = 0; outer < 3 * m + 3; ++outer) {
    const VectorXd w = c.transpose() * (d - c * l);
    Eigen::Index t = -1;
    for (Eigen::Index j = 0; j < m; ++j)
      if (!in[j] && w[j] > tol && (t < 0 || w[j] > w[t])) t = j;
    if (t < 0) break;
    in[t] = true;
    for (int inner = 0; inner < 3 * m + 3; ++inner) {
      std::vector<Eigen::Index> cols;
      for (Eigen::Index j = 0; j < m; ++j)
        if (in[j]) cols.push_back(j);
      MatrixXd cp(c.rows(), static_cast<Eigen::Index>(cols.size()));
      for (std::size_t k = 0; k < cols.size(); ++k) cp.col(k) = c.col(cols[k]);
      const VectorXd sp = cp.colPivHouseholderQr().solve(d);
      VectorXd s = VectorXd::Zero(m);
      for (std::size_t k = 0; k < cols.size(); ++k) s[cols[k]] = sp[k];
      double alpha = 1.0;
      for (const Eigen::Index j : cols)
        if (s[j] <= 0) alpha = std::min(alpha, l[j] / (l[j] - s[j]));
      l += alpha * (s - l);
      if (alpha == 1.0) break;
      for (const Eigen::Index j : cols)
        if (l[j] <= tol) {
          in[j] = false;
          l[j] = 0;
        }
    }
  }
  return l;
}

/// An active row: a path constraint (index >= 0) or a bound of variable j
/// (-1 - j), with its sign (+1: x_j <= ub, -1: x_j >= lb).
struct Active {
  int row;
  double sign = 1.0;
};

/// The gradients of the active rows at e, as the rows of a matrix.
MatrixXd active_jacobian(const Evaluation& e, const std::vector<Active>& active, int n) {
  MatrixXd a = MatrixXd::Zero(static_cast<Eigen::Index>(active.size()), n);
  for (std::size_t i = 0; i < active.size(); ++i) {
    if (active[i].row >= 0)
      for (int c = 0; c < n; ++c) a(i, c) = e.constraint_jac[static_cast<std::size_t>(active[i].row) * n + c];
    else
      a(i, -1 - active[i].row) = active[i].sign;
  }
  return a;
}

VectorXd lagrangian_gradient(const Evaluation& e, const std::vector<Active>& active, const VectorXd& lambda, int n) {
  const VectorXd g = Eigen::Map<const VectorXd>(e.cost_grad.data(), n);
  return g + active_jacobian(e, active, n).transpose() * lambda;
}

/// h(t_f) - h(0) and max_t h(0) - h(t) of the trajectory of x, m.
std::array<double, 2> altitudes(const Problem& p, const std::vector<double>& x) {
  const Trajectory t = internal::simulate(p, x);
  const double z0 = t.state.front()[model::kZ];
  double loss = 0;
  for (const auto& s : t.state) loss = std::max(loss, s[model::kZ] - z0);
  return {-(t.state.back()[model::kZ] - z0), loss};
}

}  // namespace

TransitionSensitivity transition_sensitivity(const model::Vehicle& v, const TransitionOptions& o,
                                             const TransitionResult& r, std::span<const std::size_t> parameters) {
  const std::size_t np = parameters.size();
  TransitionSensitivity out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto* d : {&out.d_objective, &out.d_t_final, &out.d_dh_final, &out.d_dh_max_loss}) d->assign(np, nan);
  if (r.status != TransitionStatus::kConverged || o.barrier || o.hard_terminal) return out;

  const OwnedProblem base = make_problem(v, o, transition_setup(v, o));
  const Problem& p = *base.problem;
  const int n = p.layout.size();
  const std::vector<double> x = p.pack(r.commands);
  Evaluation e;
  internal::evaluate(p, x, true, e, true);
  if (!e.finite) return out;
  const double scale = std::max(1.0, std::abs(e.cost));

  // Candidate active set, then least-squares multipliers; rows whose
  // multiplier has the wrong sign leave the set (they are not binding).
  std::vector<Active> active;
  for (std::size_t i = 0; i < e.constraints.size(); ++i)
    if (e.constraints[i] > -kActive) active.push_back({static_cast<int>(i)});
  const std::vector<double> lb = p.lower_bounds(), ub = p.upper_bounds();
  for (int j = 0; j < n; ++j) {
    if (x[j] - lb[j] <= kAtBound) active.push_back({-1 - j, -1.0});
    else if (ub[j] - x[j] <= kAtBound) active.push_back({-1 - j, 1.0});
  }
  // Multipliers: non-negative least squares on the stationarity condition;
  // candidates left without a multiplier are not binding, unless they sit
  // on their constraint (weakly active: the active set may change).
  const VectorXd grad = Eigen::Map<const VectorXd>(e.cost_grad.data(), n);
  const VectorXd all = nonnegative_least_squares(active_jacobian(e, active, n).transpose(), -grad);
  std::vector<Active> binding, weak;
  std::vector<double> kept;
  for (std::size_t i = 0; i < active.size(); ++i) {
    if (all[i] > 0) {
      binding.push_back(active[i]);
      kept.push_back(all[i]);
    } else if (active[i].row < 0 || e.constraints[active[i].row] > -kWeak) {
      weak.push_back(active[i]);
    }
  }
  active = std::move(binding);
  const VectorXd lambda = Eigen::Map<const VectorXd>(kept.data(), static_cast<Eigen::Index>(kept.size()));
  const int m = static_cast<int>(active.size());
  out.active = m;
  const MatrixXd a = active_jacobian(e, active, n);
  const double stationarity = lagrangian_gradient(e, active, lambda, n).lpNorm<Eigen::Infinity>();
  const bool strict = m == 0 || lambda.minCoeff() > kStrict * scale;

  // Hessian of the Lagrangian: the Gauss-Newton part 2 J_r^T J_r plus the
  // second-order terms of the residuals and of the active path rows
  // (internal::curvature; the bounds and the time term are linear).
  std::vector<double> weights(e.residuals.size()), multipliers(e.constraints.size(), 0.0);
  for (std::size_t i = 0; i < weights.size(); ++i) weights[i] = 2 * e.residuals[i];
  for (std::size_t i = 0; i < active.size(); ++i)
    if (active[i].row >= 0) multipliers[static_cast<std::size_t>(active[i].row)] = lambda(static_cast<Eigen::Index>(i));
  MatrixXd h;
  internal::curvature(p, x, weights, multipliers, internal::Kink::kFeasibleSide, h);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> jr(
      e.residual_jac.data(), static_cast<Eigen::Index>(e.residuals.size()), n);
  h.noalias() += 2.0 * jr.transpose() * jr;
  MatrixXd kkt = MatrixXd::Zero(n + m, n + m);
  kkt.topLeftCorner(n, n) = h;
  kkt.topRightCorner(n, m) = a.transpose();
  kkt.bottomLeftCorner(m, n) = a;
  const Eigen::FullPivLU<MatrixXd> lu(kkt);
  const bool regular = lu.rank() == n + m;

  // Parameter partials at the same scaled x: f, the active rows and the
  // Lagrangian's gradient, by central differences of whole problems.
  const auto table = model::parameter_table();
  const internal::SetupDerivatives setup = internal::setup_derivatives(v, p.setup);
  MatrixXd rhs(n + m, static_cast<Eigen::Index>(np));
  std::vector<OwnedProblem> plus(np), minus(np);
  std::vector<Evaluation> ep(np), em(np);
  std::vector<double> step(np), up_offset(np), down_offset(np);  // file units
  for (std::size_t k = 0; k < np; ++k) {
    const model::ParameterInfo& info = table[parameters[k]];
    const double p0 = model::get_file_value(v, info);
    step[k] = kParameterStep * std::max(std::abs(p0), 1e-2);
    // At an end of the parameter's range (k_w = 1, say) the pair of
    // values moves inside it: a difference quotient one step off centre.
    double up = p0 + step[k], down = p0 - step[k];
    if (up > info.upper || (info.upper_open && up >= info.upper)) up = p0, down = p0 - 2 * step[k];
    if (down < info.lower || (info.lower_open && down <= info.lower)) down = p0, up = p0 + 2 * step[k];
    model::Vehicle vp = v, vm = v;
    model::set_file_value(vp, info, up);
    model::set_file_value(vm, info, down);
    up_offset[k] = up - p0;
    down_offset[k] = down - p0;
    const double unit = model::struct_per_file_unit(info);
    plus[k] = make_problem(vp, o, internal::moved_setup(p.setup, setup, parameters[k], (up - p0) * unit));
    minus[k] = make_problem(vm, o, internal::moved_setup(p.setup, setup, parameters[k], (down - p0) * unit));
    internal::evaluate(*plus[k].problem, x, true, ep[k]);
    internal::evaluate(*minus[k].problem, x, true, em[k]);
    double dg_lambda = 0;
    for (int i = 0; i < m; ++i) {
      const double dg = active[i].row >= 0 ? (ep[k].constraints[active[i].row] - em[k].constraints[active[i].row]) / (2 * step[k])
                                          : 0.0;  // bounds do not move with the vehicle
      rhs(n + i, k) = -dg;
      dg_lambda += lambda[i] * dg;
    }
    rhs.col(k).head(n) =
        -(lagrangian_gradient(ep[k], active, lambda, n) - lagrangian_gradient(em[k], active, lambda, n)) / (2 * step[k]);
    out.d_objective[k] = (ep[k].cost - em[k].cost) / (2 * step[k]) + dg_lambda;
  }
  if (!regular) return out;
  const MatrixXd dz = lu.solve(rhs);
  for (std::size_t k = 0; k < np; ++k) {
    out.d_t_final[k] = dz(n - 1, k);
    // Altitudes: the total derivative along (dx/dp, p) in one difference
    // quotient, at the parameter values of the two problems.
    std::vector<double> xp = x, xm = x;
    for (int j = 0; j < n; ++j) {
      xp[j] += up_offset[k] * dz(j, k);
      xm[j] += down_offset[k] * dz(j, k);
    }
    const auto hp = altitudes(*plus[k].problem, xp), hm = altitudes(*minus[k].problem, xm);
    out.d_dh_final[k] = (hp[0] - hm[0]) / (2 * step[k]);
    out.d_dh_max_loss[k] = (hp[1] - hm[1]) / (2 * step[k]);
  }
  const auto finite = [](const std::vector<double>& d) {
    return std::all_of(d.begin(), d.end(), [](double y) { return std::isfinite(y); });
  };
  // A weakly active row (on its constraint, no multiplier) keeps the
  // derivatives valid only if it stays on its constraint to first order for
  // every parameter (a duplicate of an active row, say); else a small change
  // of the parameter one way or the other changes the active set.
  const MatrixXd aw = active_jacobian(e, weak, n);
  bool stays = true;
  for (std::size_t k = 0; k < np && stays; ++k)
    for (std::size_t i = 0; i < weak.size() && stays; ++i) {
      const int row = weak[i].row;
      const double dc_dp = row >= 0 ? (ep[k].constraints[row] - em[k].constraints[row]) / (2 * step[k]) : 0.0;
      const double along = aw.row(static_cast<Eigen::Index>(i)).dot(dz.col(k).head(n));
      stays = std::abs(along + dc_dp) <= kStays * (std::abs(along) + std::abs(dc_dp) + dz.col(k).head(n).norm());
    }
  out.valid = stays && finite(out.d_objective) && finite(out.d_t_final) && finite(out.d_dh_final) &&
              finite(out.d_dh_max_loss) && strict && stationarity <= 10 * o.optimality_tolerance * scale;
  return out;
}

}  // namespace tailsweep::engine
