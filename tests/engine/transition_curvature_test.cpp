// The second-order terms of the transition Lagrangian (internal::curvature):
// the Hessian of sum_r w_r residual_r + sum_j z_j c_j, by the second-order
// adjoint of the RK4 chain, matches central differences of its exact
// gradient (sum_r w_r grad residual_r + sum_j z_j grad c_j) in every
// actuator mode, with every cost term weighted and pitch and thrust rows
// carrying multipliers.
#include "../../engine/src/transition_problem.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "tailsweep/engine/transition.hpp"

namespace tailsweep::engine {
namespace {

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

TEST(TransitionCurvature, MatchesCentralDifferencesOfTheGradient) {
  const model::Vehicle v{};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  for (model::ActuatorMode mode : {model::ActuatorMode::kIdeal, model::ActuatorMode::kLag, model::ActuatorMode::kDelay}) {
    SCOPED_TRACE(std::string(to_string(mode)));
    TransitionOptions o;
    o.objective = Objective::kForwardJ2;  // every term weighted: altitude, smoothness, effort
    o.actuator = mode;
    o.intervals = 6;
    const internal::Problem p(v, o, transition_setup(v, o));
    std::vector<double> x(p.layout.size());
    for (int k = 0; k < p.layout.n; ++k) {
      x[k] = -0.6 + 1.2 * U(rng);
      x[p.layout.n + k] = 0.3 + 0.4 * U(rng);
    }
    x.back() = 1.0 + U(rng);
    internal::Evaluation e;
    internal::evaluate(p, x, false, e, true);
    std::vector<double> w(e.residuals.size()), z(e.constraints.size(), 0.0);
    for (double& wr : w) wr = U(rng) - 0.5;
    for (std::size_t j = 0; j < z.size(); j += 3) z[j] = U(rng);  // pitch and thrust rows alike
    Eigen::MatrixXd M;
    internal::curvature(p, x, w, z, M);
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

}  // namespace
}  // namespace tailsweep::engine
