// The Gauss-Newton SQP of the transition problem: its least-squares form of
// the cost (residuals and their Jacobian) matches the cost and its
// gradient, and the solver reaches a first-order stationary point of
// forward J1 from hover that a restart does not improve, and it prunes a
// start that cannot come near a better start's objective or that reaches
// the basin of a known answer.
#include "../../engine/src/transition_sqp.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <random>

#include <gtest/gtest.h>

#include "tailsweep/engine/transition.hpp"

namespace tailsweep::engine {
namespace {

TEST(TransitionSqp, ResidualsRebuildTheCostAndItsGradient) {
  const model::Vehicle v{};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  for (model::ActuatorMode mode : {model::ActuatorMode::kIdeal, model::ActuatorMode::kLag, model::ActuatorMode::kDelay}) {
    SCOPED_TRACE(std::string(to_string(mode)));
    TransitionOptions o;
    o.objective = Objective::kForwardJ2;  // every term weighted: altitude, smoothness, effort
    o.actuator = mode;
    o.intervals = 8;
    const internal::Problem p(v, o, transition_setup(v, o));
    std::vector<double> x(p.layout.size());
    for (int k = 0; k < p.layout.n; ++k) {
      x[k] = -0.8 + 1.6 * U(rng);
      x[p.layout.n + k] = 0.3 + 0.4 * U(rng);
    }
    x.back() = 1.0 + U(rng);
    internal::Evaluation e;
    internal::evaluate(p, x, true, e, true);
    ASSERT_TRUE(e.finite);
    double sq = 0;
    for (double r : e.residuals) sq += r * r;
    EXPECT_NEAR(sq + e.linear, e.cost, 1e-12 * std::max(1.0, e.cost));
    // Gradient of |r|^2 + linear: 2 J_r^T r plus W_t on t_f.
    const std::size_t nv = x.size();
    for (std::size_t c = 0; c < nv; ++c) {
      double gc = c + 1 == nv ? o.weights.value_or(default_weights(o.objective)).time : 0.0;
      for (std::size_t i = 0; i < e.residuals.size(); ++i) gc += 2 * e.residuals[i] * e.residual_jac[i * nv + c];
      EXPECT_NEAR(gc, e.cost_grad[c], 1e-9 * std::max(1.0, std::abs(e.cost_grad[c]))) << "x" << c;
    }
  }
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
  // A bar it cannot beat: stopped once its pace says so, feasible, above
  // the bar, before the work of the free solve.
  const double bar = 0.5 * minimum;
  const internal::SqpResult pruned = internal::gauss_newton_sqp(p, guess, 3000, 60.0, bar);
  EXPECT_TRUE(pruned.pruned);
  EXPECT_FALSE(pruned.stationary);
  EXPECT_LT(pruned.iterations, free.iterations);
  internal::evaluate(p, pruned.x, false, e);
  EXPECT_GT(e.cost, bar * (1 - internal::kMustGain));
  for (double c : e.constraints) EXPECT_LE(c, 1e-8);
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

}  // namespace
}  // namespace tailsweep::engine
