// The dense interior-point QP solver: known minimisers (unconstrained, one
// active row, active bounds), KKT conditions on a random QP, a degenerate
// problem (duplicated and weakly active rows) and an infeasible one.
#include "../../engine/src/dense_qp.hpp"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace {

using tailsweep::engine::internal::QpResult;
using tailsweep::engine::internal::solve_qp;

constexpr double kTol = 1e-10;  // the solver's own tolerance; answers are checked to 1e-7

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

TEST(DenseQp, UnconstrainedMinimiserIsNewtonStep) {
  Eigen::MatrixXd H(2, 2);
  H << 4, 1, 1, 3;
  const Eigen::VectorXd g = vec({1, 2});
  const QpResult r = solve_qp(H, g, Eigen::MatrixXd(0, 2), Eigen::VectorXd(0), vec({-10, -10}), vec({10, 10}), kTol);
  ASSERT_EQ(r.status, QpResult::Status::kSolved);
  const Eigen::VectorXd expect = -H.ldlt().solve(g);
  EXPECT_LT((r.d - expect).lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_LT(r.z_lo.lpNorm<Eigen::Infinity>() + r.z_hi.lpNorm<Eigen::Infinity>(), 1e-7);
}

TEST(DenseQp, OneActiveRowGivesProjectionAndMultiplier) {
  // min 1/2 |d|^2 - (2, 2) d subject to d1 + d2 <= 1: d = (1/2, 1/2), z = 3/2.
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd A(1, 2);
  A << 1, 1;
  const QpResult r = solve_qp(H, vec({-2, -2}), A, vec({1}), vec({-5, -5}), vec({5, 5}), kTol);
  ASSERT_EQ(r.status, QpResult::Status::kSolved);
  EXPECT_NEAR(r.d(0), 0.5, 1e-7);
  EXPECT_NEAR(r.d(1), 0.5, 1e-7);
  EXPECT_NEAR(r.z(0), 1.5, 1e-7);
}

TEST(DenseQp, ActiveBoundsClipASeparableProblem) {
  // Diagonal H: each coordinate is the clipped Newton step, and the bound
  // multiplier is the gradient at the bound.
  const Eigen::MatrixXd H = vec({1, 2, 4}).asDiagonal();
  const Eigen::VectorXd g = vec({-3, 1, 0.4});
  const QpResult r = solve_qp(H, g, Eigen::MatrixXd(0, 3), Eigen::VectorXd(0), vec({0, 0, -1}), vec({1, 1, 1}), kTol);
  ASSERT_EQ(r.status, QpResult::Status::kSolved);
  EXPECT_NEAR(r.d(0), 1.0, 1e-7);   // upper bound, z_hi = 3 - 1
  EXPECT_NEAR(r.z_hi(0), 2.0, 1e-7);
  EXPECT_NEAR(r.d(1), 0.0, 1e-7);   // lower bound, z_lo = 1
  EXPECT_NEAR(r.z_lo(1), 1.0, 1e-7);
  EXPECT_NEAR(r.d(2), -0.1, 1e-7);  // interior
}

TEST(DenseQp, RandomProblemMeetsKkt) {
  std::mt19937 rng(7);
  std::normal_distribution<double> N;
  const int n = 12, m = 40;
  Eigen::MatrixXd R(n, n), A(m, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) R(i, j) = N(rng);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = N(rng);
  const Eigen::MatrixXd H = R.transpose() * R + 0.1 * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd g(n), b(m);
  for (int i = 0; i < n; ++i) g(i) = 10 * N(rng);
  for (int i = 0; i < m; ++i) b(i) = std::abs(N(rng));  // d = 0 feasible
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, -0.5), hi = Eigen::VectorXd::Constant(n, 0.7);
  const QpResult r = solve_qp(H, g, A, b, lo, hi, kTol);
  ASSERT_EQ(r.status, QpResult::Status::kSolved);
  // Stationarity, primal and dual feasibility, complementarity.
  const Eigen::VectorXd grad = H * r.d + g + A.transpose() * r.z - r.z_lo + r.z_hi;
  EXPECT_LT(grad.lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_LT((A * r.d - b).maxCoeff(), 1e-8);
  EXPECT_GE(r.z.minCoeff(), 0.0);
  EXPECT_LT((r.z.array() * (b - A * r.d).array()).abs().maxCoeff(), 1e-7);
  EXPECT_LT((r.z_lo.array() * (r.d - lo).array()).abs().maxCoeff(), 1e-7);
  EXPECT_LT((r.z_hi.array() * (hi - r.d).array()).abs().maxCoeff(), 1e-7);
  // Some constraints are active (the unconstrained minimiser is far outside).
  EXPECT_GT(r.z.sum() + r.z_lo.sum() + r.z_hi.sum(), 1e-3);
}

TEST(DenseQp, DegenerateDuplicatedRowsAtAVertex) {
  // min (d1 - 1)^2 + (d2 - 1)^2 with d1 + d2 <= 0 twice, d1 <= 0 and
  // d2 <= 0 (three rows through the answer d = 0, linearly dependent):
  // the answer is unique, the multipliers are not.
  const Eigen::MatrixXd H = 2 * Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd A(4, 2);
  A << 1, 1, 1, 1, 1, 0, 0, 1;
  const QpResult r = solve_qp(H, vec({-2, -2}), A, vec({0, 0, 0, 0}), vec({-3, -3}), vec({3, 3}), kTol);
  ASSERT_EQ(r.status, QpResult::Status::kSolved);
  EXPECT_LT(r.d.lpNorm<Eigen::Infinity>(), 1e-7);
  const Eigen::VectorXd grad = H * r.d + vec({-2, -2}) + A.transpose() * r.z;
  EXPECT_LT(grad.lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_GE(r.z.minCoeff(), 0.0);
}

TEST(DenseQp, InfeasibleRowsAreReported) {
  // d1 >= 1 (as -d1 <= -1) and d1 <= -1 cannot both hold.
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd A(2, 2);
  A << -1, 0, 1, 0;
  const QpResult r = solve_qp(H, vec({0, 0}), A, vec({-1, -1}), vec({-5, -5}), vec({5, 5}), kTol);
  EXPECT_NE(r.status, QpResult::Status::kSolved);
}

TEST(DenseQp, RowsContradictingTheBoundsAreReported) {
  // d1 + d2 >= 3 with both in [0, 1].
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd A(1, 2);
  A << -1, -1;
  const QpResult r = solve_qp(H, vec({0, 0}), A, vec({-3}), vec({0, 0}), vec({1, 1}), kTol);
  EXPECT_NE(r.status, QpResult::Status::kSolved);
}

}  // namespace
