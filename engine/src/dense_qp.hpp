// A small dense convex QP solver (private to the engine):
//   min 1/2 d^T H d + g^T d   subject to   A d <= b,  lo <= d <= hi,
// H symmetric positive definite, by a primal-dual interior-point method with
// Mehrotra's predictor-corrector. Sized for tens of variables and a few
// hundred rows (the transition SQP subproblem): the bounds enter the
// normal equations as a diagonal, the rows as A^T D A (rows zero beyond a
// prefix of the variables cost less: row_gram.hpp).
#pragma once

#include <Eigen/Core>

namespace tailsweep::engine::internal {

struct QpResult {
  enum class Status { kSolved, kInfeasible, kIterationLimit };
  Status status = Status::kIterationLimit;
  Eigen::VectorXd d;      ///< the minimiser
  Eigen::VectorXd z;      ///< multipliers of the rows A d <= b (>= 0)
  Eigen::VectorXd z_lo;   ///< multipliers of d >= lo (>= 0)
  Eigen::VectorXd z_hi;   ///< multipliers of d <= hi (>= 0)
  int iterations = 0;
  /// The Cholesky factor L (lower triangle) of the last iteration's normal
  /// equations N = L L^T (the Hessian plus the barrier terms of rows and
  /// bounds, dense_qp.cpp); `normal_ok` false where that factorisation failed.
  Eigen::MatrixXd normal;
  bool normal_ok = false;
  /// v <- N^-1 v with the factor above (normal_ok only).
  void solve_normal(Eigen::VectorXd& v) const;
};

/// Solves the QP above. `lo <= hi` element-wise (finite). Stops when the
/// dual residual, the row and bound residuals and the complementarity
/// s^T z / m all fall below `tolerance` relative to the data's scale;
/// kInfeasible when the rows and bounds admit no point (the iterates'
/// primal residual stalls while the multipliers grow without bound).
QpResult solve_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
                  const Eigen::VectorXd& b, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                  double tolerance = 1e-10, int max_iterations = 100);

}  // namespace tailsweep::engine::internal
