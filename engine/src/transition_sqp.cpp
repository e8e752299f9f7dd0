// Gauss-Newton SQP of transition_sqp.hpp. Per iteration: the QP
//   min 1/2 d^T (2 J_r^T J_r [+ M] + lambda I) d + g^T d
//   s.t. c + C d <= 0 (the path rows near activity), lb - x <= d <= ub - x,
// solved by the interior-point QP of dense_qp.hpp (variables in time order,
// time_order, so that its rows are prefix-sparse); then a backtracking line
// search on the l1 merit f + nu sum max(0, c_i) (nu above the QP's largest
// multiplier), trial points simulated without sensitivities, a failed full
// step corrected once by the geodesic acceleration. lambda falls
// after a full step and rises after a short or failed one. M: the exact
// second-order terms, in the slow tail (below).
#include "transition_sqp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "dense_qp.hpp"

namespace tailsweep::engine::internal {
namespace {

/// Sum of the positive parts of the path constraints (their l1 violation).
double violation(const Evaluation& e) {
  double v = 0;
  for (double c : e.constraints) v += std::max(c, 0.0);
  return v;
}

constexpr double kViolation = 1e-8;   // largest accepted path violation (as optimality_measure)
constexpr double kNearRow = 0.25;           // a path row enters the QP above -kNearRow (rad^2 or scaled thrust)
constexpr double kArmijo = 1e-4;
constexpr double kQpRoundOff = 1e-14;  // QP tolerance of a second solve (below)
constexpr int kBacktracks = 8;
constexpr int kMaxIterations = 200;
// Pruning (transition_sqp.hpp): the pace is measured over kPruneWindow
// iterations, from iteration kPruneAfter on (on static-vs-dynamic, windows
// of 5 and 10 give the same answers; 5 takes 5 % fewer gradient evaluations).
constexpr int kPruneAfter = 3 * kPruneWindow;
// The pace is projected over at most this many further iterations: 50
// keeps every answer of every example (and prunes 11 % of static-vs-
// dynamic's gradient evaluations); 25 loses the best basin of backward J2
// from (0, -20), 10 also that of backward J1 from (-5, -10).
constexpr int kPruneHorizon = 50;
// lambda after a full step and after one shortened below a quarter (forward
// J1 from hover: 66 iterations with 2 and 10, 102 with 10 and 4, 200+ with 3 and 4).
constexpr double kDown = 2, kUp = 10;
constexpr double kLambdaMin = 1e-10, kLambdaMax = 1e8;  // relative to max(1, mean diag of the Hessian model)

// Exact curvature in the tail (docs/solvers.md, "Exact curvature in the
// tail"): once the cost gains less than kTailGain of itself over
// kPruneWindow iterations (from iteration kPruneAfter on) and lies below the
// bar, the Hessian model adds the second-order terms of the residuals and of
// the path rows (transition_problem.hpp, curvature(), with the last QP's
// multipliers), evaluated at most kCurvatureBudget times per run, each for
// kCurvatureEvery iterations; then Gauss-Newton again. On forward J1 from
// hover (lag) the fine solve takes 43 gradient evaluations instead of 81; more
// evaluations, or every 5 iterations, cost more on static-vs-dynamic than
// they gain.
constexpr double kTailGain = 1e-3;
constexpr int kCurvatureEvery = 10;
constexpr int kCurvatureBudget = 2;

/// Whether the run has reached its slow tail: the cost gained less than
/// kTailGain of itself over the last kPruneWindow iterations.
bool in_tail(const std::vector<double>& history) {
  const int k = static_cast<int>(history.size());
  return k > kPruneAfter && history[k - 1 - kPruneWindow] - history.back() < kTailGain * std::abs(history.back());
}

/// H + M made positive semidefinite: its eigenvalues floored at zero (the
/// damping added afterwards makes it definite).
void add_curvature(Eigen::MatrixXd& H, const Eigen::MatrixXd& M) {
  H += M;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
  H.noalias() = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
}

/// Whether a feasible iterate of cost `cost` after `history` (the costs of
/// every iteration so far, `cost` last) cannot reach bar (1 - kMustGain)
/// within kPruneHorizon more iterations (or by the iteration limit) at its
/// pace over the last kPruneWindow iterations.
bool cannot_reach(const std::vector<double>& history, double bar) {
  const int k = static_cast<int>(history.size());
  const double cost = history.back(), goal = bar * (1 - kMustGain);
  if (k <= kPruneAfter || !(cost > goal)) return false;
  const double pace = (history[k - 1 - kPruneWindow] - cost) / kPruneWindow;
  return pace * std::min(kMaxIterations - k, kPruneHorizon) < cost - goal;
}

}  // namespace

// crawls (transition_sqp.hpp). The backward J2 default guess of
// paper-backward sat at J = 882 for 150 iterations at lambda about 7e3; on
// static-vs-dynamic the crawl rule moved 5 answers, 2 lower (backward J3
// from (5, -15) by 4.2 %) and 3 higher by at most 2e-5. The stall rule:
// docs/solvers.md, "A stall at round-off ends the SQP".
bool crawls(const std::vector<double>& history, double lambda) {
  const int k = static_cast<int>(history.size());
  if (k <= kPruneWindow) return false;
  const double gain = history[k - 1 - kPruneWindow] - history.back(), size = std::abs(history.back());
  return gain < kStallGain * size || (lambda > kCrawlDamping && gain < kCrawlGain * size);
}

double basin_distance(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t tf = a.size() - 1;
  double d = std::abs(a[tf] - b[tf]) / std::max(1.0, std::abs(a[tf]));
  for (std::size_t c = 0; c < tf; ++c) d = std::max(d, std::abs(a[c] - b[c]));
  return d;
}

// geodesic_correction (transition_sqp.hpp).
Eigen::VectorXd geodesic_correction(const QpResult& qp, const Eigen::MatrixXd& Jq, const std::vector<double>& r0,
                                    const std::vector<double>& r1) {
  if (!qp.normal_ok) return {};
  const Eigen::Index nr = static_cast<Eigen::Index>(r0.size());
  const Eigen::VectorXd rvv =
      2.0 * (Eigen::Map<const Eigen::VectorXd>(r1.data(), nr) - Eigen::Map<const Eigen::VectorXd>(r0.data(), nr) -
             Jq * qp.d);
  Eigen::VectorXd a = -2.0 * (Jq.transpose() * rvv);
  qp.solve_normal(a);
  if (!(2.0 * a.norm() <= kGeodesicRatio * qp.d.norm())) return {};
  return qp.d + 0.5 * a;
}


SqpResult gauss_newton_sqp(const Problem& p, std::vector<double> x, int max_evaluations, double time_left_s,
                           double bar, const std::vector<std::vector<double>>& known, bool curvature) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const int nv = p.layout.size();
  const std::vector<double> lbv = p.lower_bounds(), ubv = p.upper_bounds();
  const std::vector<int> order = time_order(p.layout);
  const Eigen::VectorXd lb = Eigen::Map<const Eigen::VectorXd>(lbv.data(), nv)(order),
                        ub = Eigen::Map<const Eigen::VectorXd>(ubv.data(), nv)(order);
  SqpResult out;
  Evaluation e, trial;
  evaluate(p, x, true, e, true);
  out.evaluations = out.gradient_evaluations = 1;
  if (!e.finite) throw std::runtime_error("the simulation diverged (non-finite state)");
  double lambda = 1e-6, nu = 0;
  Eigen::MatrixXd H(nv, nv), C, Jq;
  Eigen::VectorXd b;
  std::vector<int> rows, live;
  std::vector<double> history;  // cost at every iterate
  // The exact curvature terms (QP order), how many times they were
  // evaluated and for how many more iterations the last one serves, and the
  // multiplier of every path row from the last QP.
  Eigen::MatrixXd M;
  int curvatures = 0, serves = 0;
  std::vector<double> multipliers(e.constraints.size(), 0.0), weights;
  while (true) {
    out.optimality = optimality_measure(p, x, e, e.cost_grad, e.cost);
    if (out.optimality <= p.options.optimality_tolerance) {
      out.stationary = true;
      break;
    }
    if (out.iterations >= kMaxIterations || out.evaluations >= max_evaluations || elapsed() >= time_left_s) break;
    history.push_back(e.cost);
    if (cannot_reach(history, bar)) {
      out.pruned = true;
      break;
    }
    if (std::any_of(known.begin(), known.end(), [&](const auto& k) { return basin_distance(k, x) < kSameBasin; })) {
      out.joined = true;
      break;
    }
    ++out.iterations;
    const Eigen::Index nr = static_cast<Eigen::Index>(e.residuals.size());
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
        e.residual_jac.data(), nr, nv);
    // Rows of the residuals' Jacobian that are zero (the altitude residuals
    // of an objective without altitude weight) add nothing to the model.
    live.clear();
    for (Eigen::Index r = 0; r < nr; ++r)
      if ((J.row(r).array() != 0.0).any()) live.push_back(static_cast<int>(r));
    Jq = J(live, order);
    H.setZero();
    H.selfadjointView<Eigen::Lower>().rankUpdate(Jq.transpose(), 2.0);
    H.triangularView<Eigen::StrictlyUpper>() = H.transpose();
    if (curvature && serves == 0 && curvatures < kCurvatureBudget &&
        (curvatures > 0 || (in_tail(history) && e.cost < bar))) {
      weights.resize(e.residuals.size());
      for (std::size_t r = 0; r < weights.size(); ++r) weights[r] = 2 * e.residuals[r];
      internal::curvature(p, x, weights, multipliers, Kink::kAcross, M);
      M = M(order, order).eval();
      ++curvatures;
      serves = kCurvatureEvery;
    }
    if (serves > 0) {
      add_curvature(H, M);
      --serves;
    }
    const double scale = std::max(1.0, H.diagonal().mean());
    H.diagonal().array() += lambda * scale;
    rows.clear();
    for (std::size_t i = 0; i < e.constraints.size(); ++i)
      if (e.constraints[i] > -kNearRow) rows.push_back(static_cast<int>(i));
    C.resize(static_cast<Eigen::Index>(rows.size()), nv);
    b.resize(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) {
      C.row(static_cast<Eigen::Index>(k)) =
          Eigen::Map<const Eigen::RowVectorXd>(&e.constraint_jac[static_cast<std::size_t>(rows[k]) * nv], nv)(order);
      b(static_cast<Eigen::Index>(k)) = -e.constraints[rows[k]];
    }
    const Eigen::VectorXd g = Eigen::Map<const Eigen::VectorXd>(e.cost_grad.data(), nv)(order),
                          xv = Eigen::Map<const Eigen::VectorXd>(x.data(), nv)(order);
    QpResult qp = solve_qp(H, g, C, b, lb - xv, ub - xv);
    // Near a stationary point the step's gain falls below the QP's accuracy
    // (1e-10 of the data's scale) and its slope can come out positive: the
    // QP is solved once more to round-off before the iterate counts as
    // stalled (forward J1 at tolerance 1e-7 stalled so at optimality 5e-5).
    if (qp.status == QpResult::Status::kSolved && !(g.dot(qp.d) - nu * violation(e) < 0)) {
      QpResult exact = solve_qp(H, g, C, b, lb - xv, ub - xv, kQpRoundOff);
      if (exact.status == QpResult::Status::kSolved) qp = std::move(exact);
    }
    if (qp.status != QpResult::Status::kSolved) {
      lambda *= 10;
      if (lambda > kLambdaMax) break;
      continue;
    }
    std::fill(multipliers.begin(), multipliers.end(), 0.0);
    for (std::size_t k = 0; k < rows.size(); ++k) multipliers[rows[k]] = qp.z(static_cast<Eigen::Index>(k));
    // l1 merit and its directional derivative along the QP step.
    if (qp.z.size() > 0) nu = std::max(nu, 2.0 * qp.z.maxCoeff());
    const double viol = violation(e);
    const double merit = e.cost + nu * viol;
    const double slope = g.dot(qp.d) - nu * viol;
    if (!(slope < 0)) break;  // no descent left at this curvature: the iterate has stalled
    // Backtracking along the step; a full step that fails is corrected
    // once for the residuals' curvature along it (geodesic_correction), and
    // the corrected step is tried in full before the halving goes on.
    Eigen::VectorXd step = qp.d;
    double step_slope = slope;
    double alpha = 1.0;
    bool accepted = false;
    std::vector<double> xt(nv);
    for (int k = 0; k < kBacktracks && out.evaluations < max_evaluations; ++k, alpha *= 0.5) {
      for (int c = 0; c < nv; ++c) xt[order[c]] = std::clamp(x[order[c]] + alpha * step(c), lbv[order[c]], ubv[order[c]]);
      evaluate(p, xt, false, trial, k == 0);
      ++out.evaluations;
      if (trial.finite && trial.cost + nu * violation(trial) <= merit + kArmijo * alpha * step_slope) {
        accepted = true;
        break;
      }
      if (k == 0 && trial.finite) {
        const Eigen::VectorXd corrected = geodesic_correction(qp, J(Eigen::all, order), e.residuals, trial.residuals);
        if (corrected.size() > 0) {
          if (const double corrected_slope = g.dot(corrected) - nu * viol; corrected_slope < 0) {
            step = corrected;
            step_slope = corrected_slope;
            alpha = 2.0;  // the corrected step next, in full
          }
        }
      }
    }
    if (!accepted) {
      lambda *= 10;
      if (lambda > kLambdaMax) break;
      continue;
    }
    lambda = alpha == 1.0 ? std::max(lambda / kDown, kLambdaMin) : (alpha < 0.25 ? lambda * kUp : lambda);
    if (lambda > kLambdaMax) break;  // only vanishing steps are accepted: the iterate has stalled (at a kink)
    if (crawls(history, lambda)) break;
    x = xt;
    evaluate(p, x, true, e, true);
    ++out.evaluations;
    ++out.gradient_evaluations;
    if (!e.finite) throw std::runtime_error("the simulation diverged (non-finite state)");
  }
  // Stationary also needs the path constraints held (optimality_measure is
  // infinite above kViolation, so this holds whenever it is finite).
  out.stationary = out.stationary && std::all_of(e.constraints.begin(), e.constraints.end(),
                                                 [](double c) { return c <= kViolation; });
  out.x = std::move(x);
  return out;
}

}  // namespace tailsweep::engine::internal
