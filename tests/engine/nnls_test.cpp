// Nonnegative least squares: a known answer with one component held at
// zero, the KKT conditions on random problems, and nearly parallel columns
// (like the path rows of neighbouring sub-steps on one bound).
#include "../../engine/src/nnls.hpp"

#include <algorithm>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace {

using tailsweep::engine::internal::nonnegative_least_squares;

TEST(Nnls, NegativeLeastSquaresComponentIsHeldAtZero) {
  // min |y - (2, -1)| over y >= 0 with A = I: y = (2, 0), residual (0, 1).
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::Vector2d b(-2, 1);
  const Eigen::VectorXd y = nonnegative_least_squares(A, b, 10);
  EXPECT_NEAR(y(0), 2.0, 1e-12);
  EXPECT_EQ(y(1), 0.0);
}

TEST(Nnls, NoColumnsGiveNoMultipliers) {
  // No active row at all (a case whose answer touches no constraint).
  const Eigen::MatrixXd A(3, 0);
  EXPECT_EQ(nonnegative_least_squares(A, Eigen::Vector3d(1, 2, 3), 10).size(), 0);
}

TEST(Nnls, RandomProblemsMeetTheKktConditions) {
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const int m = 5 + trial % 7, k = 3 + trial % 9;
    Eigen::MatrixXd A(m, k);
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i) {
      b(i) = N(rng);
      for (int j = 0; j < k; ++j) A(i, j) = N(rng);
    }
    const Eigen::VectorXd y = nonnegative_least_squares(A, b, 3 * k);
    // y >= 0; the gradient A^T (A y + b) vanishes on y > 0 and is >= 0 on y = 0.
    const Eigen::VectorXd grad = A.transpose() * (A * y + b);
    const double scale = 1e-9 * (1 + A.norm() * A.norm() * (1 + y.norm()) + A.norm() * b.norm());
    for (int j = 0; j < k; ++j) {
      EXPECT_GE(y(j), 0.0) << "trial " << trial;
      if (y(j) > 0) EXPECT_NEAR(grad(j), 0.0, scale) << "trial " << trial << ", column " << j;
      else EXPECT_GE(grad(j), -scale) << "trial " << trial << ", column " << j;
    }
  }
}

TEST(Nnls, NearlyParallelColumnsFitAtLeastAsWellAsAnyOne) {
  // Five near copies of one column and a sixth: the nonnegative fit is no
  // worse than the best nonnegative multiple of any single column.
  Eigen::MatrixXd A(3, 6);
  for (int j = 0; j < 5; ++j) A.col(j) << 1, 1 + 1e-3 * j, 0.1 - 1e-4 * j;
  A.col(5) << 0, -1, 1;
  const Eigen::Vector3d b(-1, -1.01, -0.3);
  const Eigen::VectorXd y = nonnegative_least_squares(A, b, 18);
  EXPECT_GE(y.minCoeff(), 0.0);
  double best = b.norm();
  for (int j = 0; j < 6; ++j) {
    const double t = std::max(0.0, -A.col(j).dot(b) / A.col(j).squaredNorm());
    best = std::min(best, (t * A.col(j) + b).norm());
  }
  EXPECT_LE((A * y + b).norm(), best + 1e-12);
}

}  // namespace
