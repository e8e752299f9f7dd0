// The Gauss-Newton SQP of the transition problem: its least-squares form of
// the cost (residuals and their Jacobian) matches the cost and its
// gradient, the exact second-order terms it adds in the tail match
// differences of the gradient (and treat a command on its thrust limit as
// asked), and the solver reaches a first-order stationary point of forward
// J1 from hover that a restart does not improve, and it prunes a start that
// cannot come near a better start's objective or that reaches the basin of
// a known answer; its geodesic correction of a failed step is the
// acceleration of the residuals' exact second directional derivative.
#include "../../engine/src/transition_sqp.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <gtest/gtest.h>

#include "tailsweep/engine/transition.hpp"

namespace tailsweep::engine {
namespace {

/// A problem with every cost term weighted (forward J2: altitude,
/// smoothness, effort) on `intervals` intervals in `mode`, and a random
/// decision vector well inside its bounds.
struct RandomPoint {
  internal::Problem p;
  std::vector<double> x;
};

RandomPoint random_point(const model::Vehicle& v, model::ActuatorMode mode, int intervals, std::mt19937& rng) {
  TransitionOptions o;
  o.objective = Objective::kForwardJ2;
  o.actuator = mode;
  o.intervals = intervals;
  RandomPoint r{internal::Problem(v, o, transition_setup(v, o)), {}};
  std::uniform_real_distribution<double> U(0, 1);
  r.x.resize(static_cast<std::size_t>(r.p.layout.size()));
  for (int k = 0; k < r.p.layout.n; ++k) {
    r.x[k] = -0.8 + 1.6 * U(rng);
    r.x[r.p.layout.n + k] = 0.3 + 0.4 * U(rng);
  }
  r.x.back() = 1.0 + U(rng);
  return r;
}

constexpr model::ActuatorMode kModes[] = {model::ActuatorMode::kIdeal, model::ActuatorMode::kLag,
                                          model::ActuatorMode::kDelay};

TEST(TransitionSqp, ResidualsRebuildTheCostAndItsGradient) {
  const model::Vehicle v{};
  std::mt19937 rng(5);
  for (model::ActuatorMode mode : kModes) {
    SCOPED_TRACE(std::string(to_string(mode)));
    const auto [p, x] = random_point(v, mode, 8, rng);
    internal::Evaluation e;
    internal::evaluate(p, x, true, e, true);
    ASSERT_TRUE(e.finite);
    double sq = 0;
    for (double r : e.residuals) sq += r * r;
    EXPECT_NEAR(sq + e.linear, e.cost, 1e-12 * std::max(1.0, e.cost));
    // Gradient of |r|^2 + linear: 2 J_r^T r plus W_t on t_f.
    const std::size_t nv = x.size();
    for (std::size_t c = 0; c < nv; ++c) {
      double gc = c + 1 == nv ? p.weights.time : 0.0;
      for (std::size_t i = 0; i < e.residuals.size(); ++i) gc += 2 * e.residuals[i] * e.residual_jac[i * nv + c];
      EXPECT_NEAR(gc, e.cost_grad[c], 1e-9 * std::max(1.0, std::abs(e.cost_grad[c]))) << "x" << c;
    }
  }
}

/// sum_r w_r grad residual_r + sum_j z_j grad c_j at x.
Eigen::VectorXd weighted_gradient(const internal::Problem& p, const std::vector<double>& x,
                                  const std::vector<double>& w, const std::vector<double>& z) {
  internal::Evaluation e;
  internal::evaluate(p, x, true, e, true);
  const Eigen::Index nv = static_cast<Eigen::Index>(x.size());
  Eigen::VectorXd g = Eigen::VectorXd::Zero(nv);
  for (std::size_t r = 0; r < w.size(); ++r)
    g += w[r] * Eigen::Map<const Eigen::VectorXd>(&e.residual_jac[r * x.size()], nv);
  for (std::size_t j = 0; j < z.size(); ++j)
    g += z[j] * Eigen::Map<const Eigen::VectorXd>(&e.constraint_jac[j * x.size()], nv);
  return g;
}

// The second-order terms of the Lagrangian (internal::curvature), the
// Hessian of sum_r w_r residual_r + sum_j z_j c_j by the second-order
// adjoint of the RK4 chain, match central differences of that sum's exact
// gradient, with pitch and thrust rows carrying multipliers.
TEST(TransitionSqp, CurvatureMatchesCentralDifferencesOfTheGradient) {
  const model::Vehicle v{};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  for (model::ActuatorMode mode : kModes) {
    SCOPED_TRACE(std::string(to_string(mode)));
    const auto [p, x] = random_point(v, mode, 6, rng);
    internal::Evaluation e;
    internal::evaluate(p, x, false, e, true);
    std::vector<double> w(e.residuals.size()), z(e.constraints.size(), 0.0);
    for (double& wr : w) wr = U(rng) - 0.5;
    for (std::size_t j = 0; j < z.size(); j += 3) z[j] = U(rng);  // pitch and thrust rows alike
    Eigen::MatrixXd M;
    internal::curvature(p, x, w, z, internal::Kink::kFeasibleSide, M);
    const Eigen::Index nv = static_cast<Eigen::Index>(x.size());
    ASSERT_EQ(M.rows(), nv);
    EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
    // Central differences of the gradient: truncation h^2 and round-off
    // eps |g| / h, both near 1e-8 of the largest entry at h = 1e-5 (scaled
    // units, s); the local forward differences inside curvature() (steps of
    // 1e-7 relative) err by about 1e-7 of it: a bound of 1e-6.
    constexpr double kStep = 1e-5;
    Eigen::MatrixXd fd(nv, nv);
    for (Eigen::Index c = 0; c < nv; ++c) {
      std::vector<double> xp = x, xm = x;
      xp[c] += kStep;
      xm[c] -= kStep;
      fd.col(c) = (weighted_gradient(p, xp, w, z) - weighted_gradient(p, xm, w, z)) / (2 * kStep);
    }
    const double scale = fd.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    for (Eigen::Index r = 0; r < nv; ++r)
      for (Eigen::Index c = 0; c < nv; ++c)
        EXPECT_NEAR(M(r, c), 0.5 * (fd(r, c) + fd(c, r)), 1e-6 * scale) << "(" << r << ", " << c << ")";
  }
}

// A thrust command on its limit sits on the kink of its clip. At the
// answer of forward J1 from hover (lag; the first intervals climb at full
// thrust, every sub-step's thrust row active) Kink::kAcross differences
// across it, a stiff curvature of the command (a jump over a 1e-7 step,
// orders of magnitude above every smooth entry), while Kink::kFeasibleSide
// stays on the smooth branch; away from the clipped commands (the elevon
// block, t_f) the two agree.
TEST(TransitionSqp, CurvatureOfACommandOnItsLimit) {
  const model::Vehicle v{};
  TransitionOptions o;
  o.starts = 1;
  const TransitionResult r = solve_transition(v, o);
  ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
  const internal::Problem p(v, o, transition_setup(v, o));
  const std::vector<double> x = p.pack(r.commands);
  internal::Evaluation e;
  internal::evaluate(p, x, false, e, true);
  std::vector<double> w(e.residuals.size()), z(e.constraints.size(), 0.0);
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = 2 * e.residuals[i];
  Eigen::MatrixXd across, feasible;
  internal::curvature(p, x, w, z, internal::Kink::kAcross, across);
  internal::curvature(p, x, w, z, internal::Kink::kFeasibleSide, feasible);
  const int n = p.layout.n, sub = p.layout.substeps, steps = p.layout.steps;
  const double smooth = feasible.cwiseAbs().maxCoeff();
  int clipped = 0;
  for (int k = 0; k < n; ++k) {
    bool on_limit = true;
    for (int s = 0; s < sub; ++s) on_limit = on_limit && e.constraints[steps + k * sub + s] > -1e-6;
    if (!on_limit) continue;
    ++clipped;
    EXPECT_GT(across(n + k, n + k), 1e4 * smooth) << "thrust of interval " << k;
  }
  ASSERT_GT(clipped, 0) << "no command on its limit at this answer";
  EXPECT_LE((across - feasible).topLeftCorner(n, n).cwiseAbs().maxCoeff(), 1e-6 * smooth);
  EXPECT_NEAR(across(2 * n, 2 * n), feasible(2 * n, 2 * n), 1e-6 * smooth);
}

TEST(TransitionSqp, ForwardJ1FromHoverReachesAStationaryPoint) {
  const model::Vehicle v{};
  TransitionOptions o;  // forward J1, lag, n = 20
  o.starts = 1;
  const internal::Problem p(v, o, transition_setup(v, o));
  const internal::SqpResult r = internal::gauss_newton_sqp(p, p.pack(p.setup.guess), 3000, 60.0);
  internal::Evaluation e;
  internal::evaluate(p, r.x, false, e);
  const std::string counts = "SQP: iterations " + std::to_string(r.iterations) + ", gradient evaluations " +
                             std::to_string(r.gradient_evaluations) + ", simulations " +
                             std::to_string(r.evaluations) + ", J " + std::to_string(e.cost);
  EXPECT_TRUE(r.stationary) << counts;
  EXPECT_LE(r.optimality, o.optimality_tolerance) << counts;
  // A restart from its own answer does not improve it by 0.1 %.
  const internal::SqpResult again = internal::gauss_newton_sqp(p, r.x, 3000, 60.0);
  internal::Evaluation e2;
  internal::evaluate(p, again.x, false, e2);
  EXPECT_GT(e2.cost, (1 - 1e-3) * e.cost) << counts << "; restart: J " << e2.cost << " after "
                                          << again.iterations << " iterations";
}

/// Forward J1 from hover (lag, n = 20) from its default guess, and that
/// guess's free solve.
class TransitionSqpFromHover : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(free.stationary); }
  const model::Vehicle v{};
  const TransitionOptions o{};
  const internal::Problem p{v, o, transition_setup(v, o)};
  const std::vector<double> guess = p.pack(p.setup.guess);
  const internal::SqpResult free = internal::gauss_newton_sqp(p, guess, 3000, 60.0);
};

TEST_F(TransitionSqpFromHover, PrunesAStartThatCannotReachTheBar) {
  internal::Evaluation e;
  internal::evaluate(p, free.x, false, e);
  const double minimum = e.cost;
  // A bar 1 % above the start's own minimum, which it can beat by more than
  // kMustGain: it gets there, unpruned, on the same path.
  const internal::SqpResult reach = internal::gauss_newton_sqp(p, guess, 3000, 60.0, 1.01 * minimum);
  EXPECT_FALSE(reach.pruned);
  EXPECT_TRUE(reach.stationary);
  EXPECT_EQ(reach.x, free.x);
  // A bar it cannot beat: stopped once its pace says so (feasible or
  // not), above the bar, before the work of the free solve.
  const double bar = 0.5 * minimum;
  const internal::SqpResult pruned = internal::gauss_newton_sqp(p, guess, 3000, 60.0, bar);
  EXPECT_TRUE(pruned.pruned);
  EXPECT_FALSE(pruned.stationary);
  EXPECT_LT(pruned.iterations, free.iterations);
  internal::evaluate(p, pruned.x, false, e);
  EXPECT_GT(e.cost, bar * (1 - internal::kMustGain));
}

TEST_F(TransitionSqpFromHover, StopsInTheBasinOfAKnownAnswer) {
  const double inf = std::numeric_limits<double>::infinity();
  // Its own answer known: the same solve stops once it comes within kSameBasin of it.
  const internal::SqpResult joined = internal::gauss_newton_sqp(p, guess, 3000, 60.0, inf, {free.x});
  EXPECT_TRUE(joined.joined);
  EXPECT_FALSE(joined.stationary);
  EXPECT_LT(joined.iterations, free.iterations);
  EXPECT_LT(internal::basin_distance(free.x, joined.x), internal::kSameBasin);
  // An answer elsewhere (every command mirrored within its bounds) does not stop it.
  std::vector<double> elsewhere = free.x;
  for (int k = 0; k < p.layout.n; ++k) {
    elsewhere[k] = -elsewhere[k];
    elsewhere[p.layout.n + k] = 1 - elsewhere[p.layout.n + k];
  }
  const internal::SqpResult apart = internal::gauss_newton_sqp(p, guess, 3000, 60.0, inf, {elsewhere});
  EXPECT_FALSE(apart.joined);
  EXPECT_EQ(apart.x, free.x);
}

/// Residuals quadratic in x: r_i = c_i + J_i x + x^T Q_i x / 2.
struct Quadratic {
  Eigen::VectorXd c;
  Eigen::MatrixXd J;
  std::vector<Eigen::MatrixXd> Q;
  std::vector<double> at(const Eigen::VectorXd& x) const {
    std::vector<double> r(static_cast<std::size_t>(c.size()));
    for (Eigen::Index i = 0; i < c.size(); ++i) r[i] = c(i) + J.row(i).dot(x) + 0.5 * x.dot(Q[i] * x);
    return r;
  }
};

Quadratic random_quadratic(int residuals, int variables, double curvature, std::mt19937& rng) {
  std::normal_distribution<double> N(0, 1);
  Quadratic q{Eigen::VectorXd(residuals), Eigen::MatrixXd(residuals, variables), {}};
  for (int i = 0; i < residuals; ++i) {
    q.c(i) = N(rng);
    for (int j = 0; j < variables; ++j) q.J(i, j) = N(rng);
    Eigen::MatrixXd B(variables, variables);
    for (int a = 0; a < variables; ++a)
      for (int b = 0; b < variables; ++b) B(a, b) = N(rng);
    q.Q.push_back(curvature * (B + B.transpose()));
  }
  return q;
}

TEST(TransitionSqp, StopsOnAStallAtAnyDampingAndOnACrawlOnlyWhenDamped) {
  using internal::crawls;
  constexpr int w = internal::kPruneWindow;
  // Costs of J = 2 falling by `gain` (relative) over the last window.
  const auto history = [](double gain, int length) {
    std::vector<double> h(static_cast<std::size_t>(length), 2.0 * (1 + gain));
    for (int k = length - w; k < length; ++k) h[static_cast<std::size_t>(k)] = 2.0 * (1 + gain * (length - 1 - k) / w);
    return h;
  };
  const double tiny_lambda = 1e-7, damped = 10 * internal::kCrawlDamping;
  // A stall: a gain below kStallGain stops at any damping.
  EXPECT_TRUE(crawls(history(0.5 * internal::kStallGain, 20), tiny_lambda));
  EXPECT_TRUE(crawls(history(0.0, 20), tiny_lambda));
  // Above it, only a damped run stops, and only below kCrawlGain.
  EXPECT_FALSE(crawls(history(10 * internal::kStallGain, 20), tiny_lambda));
  EXPECT_TRUE(crawls(history(10 * internal::kStallGain, 20), damped));
  EXPECT_TRUE(crawls(history(0.5 * internal::kCrawlGain, 20), damped));
  EXPECT_FALSE(crawls(history(2 * internal::kCrawlGain, 20), damped));
  EXPECT_FALSE(crawls(history(0.5 * internal::kCrawlGain, 20), 0.5 * internal::kCrawlDamping));
  // No window yet: never.
  EXPECT_FALSE(crawls(history(0.0, w), damped));
}

TEST(TransitionSqp, GeodesicCorrectionIsTheAccelerationOfTheResidualsCurvature) {
  std::mt19937 rng(3);
  constexpr int kResiduals = 12, kVariables = 5;
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(kVariables, -1e3), hi = -lo;
  const Eigen::MatrixXd none(0, kVariables);
  int corrections = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Quadratic q = random_quadratic(kResiduals, kVariables, 0.02, rng);
    // The Gauss-Newton QP at x = 0 without rows, its bounds far away.
    const Eigen::MatrixXd H = 2.0 * q.J.transpose() * q.J + 1e-6 * Eigen::MatrixXd::Identity(kVariables, kVariables);
    const Eigen::VectorXd g = 2.0 * q.J.transpose() * q.c;
    const internal::QpResult qp = internal::solve_qp(H, g, none, Eigen::VectorXd(0), lo, hi);
    ASSERT_EQ(qp.status, internal::QpResult::Status::kSolved);
    const Eigen::VectorXd& v = qp.d;
    const Eigen::VectorXd corrected =
        internal::geodesic_correction(qp, q.J, q.at(Eigen::VectorXd::Zero(kVariables)), q.at(v));
    // Expected: a = -H^-1 2 J^T r_vv with r_vv,i = v^T Q_i v exactly (the
    // far bounds add barrier terms of about 1e-13 to H).
    Eigen::VectorXd rvv(kResiduals);
    for (int i = 0; i < kResiduals; ++i) rvv(i) = v.dot(q.Q[i] * v);
    const Eigen::VectorXd a = -H.ldlt().solve(2.0 * q.J.transpose() * rvv);
    if (2.0 * a.norm() > internal::kGeodesicRatio * v.norm()) {
      EXPECT_EQ(corrected.size(), 0) << "trial " << trial;
      continue;
    }
    ASSERT_EQ(corrected.size(), kVariables) << "trial " << trial;
    EXPECT_LT((corrected - (v + 0.5 * a)).norm(), 1e-8 * (1.0 + a.norm())) << "trial " << trial;
    ++corrections;
  }
  EXPECT_GE(corrections, 10);  // mild curvature: most corrections are taken
  // Strong curvature: the acceleration outweighs the step and is refused.
  const Quadratic bent = random_quadratic(kResiduals, kVariables, 50.0, rng);
  const Eigen::MatrixXd H = 2.0 * bent.J.transpose() * bent.J;
  const internal::QpResult qp =
      internal::solve_qp(H, 2.0 * bent.J.transpose() * bent.c, none, Eigen::VectorXd(0), lo, hi);
  EXPECT_EQ(internal::geodesic_correction(qp, bent.J, bent.at(Eigen::VectorXd::Zero(kVariables)), bent.at(qp.d)).size(),
            0);
}

}  // namespace
}  // namespace tailsweep::engine
