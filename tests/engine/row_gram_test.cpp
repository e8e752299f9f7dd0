// The grouped Gram update: on rows zero beyond random prefixes, given in a
// shuffled order, it equals A^T diag(w) A on the lower triangle and leaves
// the strict upper triangle alone; it also holds for dense rows, zero rows
// and fewer rows than a block; rows below a floor are left out.
#include "../../engine/src/row_gram.hpp"

#include <algorithm>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace {

using tailsweep::engine::internal::add_row_gram;
using tailsweep::engine::internal::group_rows;

/// m x n with row r nonzero only in its first width(r) columns.
Eigen::MatrixXd prefix_rows(Eigen::Index m, Eigen::Index n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<Eigen::Index> width(0, n);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
  for (Eigen::Index r = 0; r < m; ++r)
    for (Eigen::Index c = 0, w = width(rng); c < w; ++c) A(r, c) = u(rng);
  return A;
}

void expect_gram(const Eigen::MatrixXd& A, const Eigen::VectorXd& w) {
  const Eigen::Index n = A.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Constant(n, n, 7.0);
  tailsweep::engine::internal::GramWork work;
  add_row_gram(M, A, group_rows(A), w, work);
  const Eigen::MatrixXd want = Eigen::MatrixXd::Constant(n, n, 7.0) + A.transpose() * w.asDiagonal() * A;
  // Round-off of sums of m products of O(1) terms.
  const double tol = 1e-13 * static_cast<double>(A.rows() + 1) * (1 + (w.size() ? w.maxCoeff() : 0.0));
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      if (i >= j)
        EXPECT_NEAR(M(i, j), want(i, j), tol) << i << "," << j;
      else
        EXPECT_EQ(M(i, j), 7.0) << "upper triangle changed at " << i << "," << j;
    }
}

TEST(RowGram, EqualsTheDenseProductOnShuffledPrefixRows) {
  std::mt19937 rng(3);
  for (const auto& [m, n] : {std::pair<Eigen::Index, Eigen::Index>{110, 41}, {7, 5}, {3, 9}, {1, 1}}) {
    const Eigen::MatrixXd A = prefix_rows(m, n, rng);
    Eigen::VectorXd w = Eigen::VectorXd::Random(m).cwiseAbs();
    w(0) = 0;  // a row with no weight
    expect_gram(A, w);
  }
}

TEST(RowGram, DenseAndZeroRows) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(20, 6);
  A.row(4).setZero();
  A.row(11).setZero();
  expect_gram(A, Eigen::VectorXd::Constant(20, 2.0));
  expect_gram(Eigen::MatrixXd::Zero(0, 4), Eigen::VectorXd(0));
}

TEST(RowGram, LeavesOutTheRowsBelowTheFloorOnly) {
  std::mt19937 rng(5);
  const Eigen::MatrixXd A = prefix_rows(60, 20, rng);
  Eigen::VectorXd w = Eigen::VectorXd::Random(60).cwiseAbs() + Eigen::VectorXd::Constant(60, 0.5);
  std::vector<Eigen::Index> tiny;  // rows made negligible: every term below the floor
  const double floor = 1e-3;
  for (Eigen::Index r = 0; r < 60; r += 7) {
    w(r) = 0.5 * floor / std::max(1e-300, A.row(r).cwiseAbs2().maxCoeff());
    tiny.push_back(r);
  }
  const auto g = group_rows(A);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(20, 20);
  tailsweep::engine::internal::GramWork work;
  add_row_gram(M, A, g, w, work, floor);
  Eigen::VectorXd kept = w;
  for (Eigen::Index r : tiny) kept(r) = 0;
  const Eigen::MatrixXd want = A.transpose() * kept.asDiagonal() * A;
  for (Eigen::Index j = 0; j < 20; ++j)
    for (Eigen::Index i = j; i < 20; ++i) EXPECT_NEAR(M(i, j), want(i, j), 1e-12) << i << "," << j;
  // Without the floor the tiny rows count (their terms are far above round-off here).
  Eigen::MatrixXd all = Eigen::MatrixXd::Zero(20, 20);
  add_row_gram(all, A, g, w, work);
  EXPECT_GT((all - M).triangularView<Eigen::Lower>().toDenseMatrix().cwiseAbs().maxCoeff(), 1e-6);
}

TEST(RowGram, GroupsCoverEveryRowOnceInWidthOrder) {
  std::mt19937 rng(11);
  const Eigen::MatrixXd A = prefix_rows(50, 12, rng);
  const auto g = group_rows(A);
  std::vector<Eigen::Index> seen = g.order;
  std::sort(seen.begin(), seen.end());
  for (Eigen::Index r = 0; r < A.rows(); ++r) EXPECT_EQ(seen[static_cast<std::size_t>(r)], r);
  for (std::size_t k = 0; k + 1 < g.order.size(); ++k)
    EXPECT_LE(g.width[static_cast<std::size_t>(g.order[k])], g.width[static_cast<std::size_t>(g.order[k + 1])]);
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    const Eigen::Index w = g.width[static_cast<std::size_t>(r)];
    if (w > 0) {
      EXPECT_NE(A(r, w - 1), 0.0) << "row " << r;
    }
    for (Eigen::Index c = w; c < A.cols(); ++c) EXPECT_EQ(A(r, c), 0.0) << "row " << r << " beyond its width";
  }
}

}  // namespace
