// Lawson-Hanson active-set NNLS of nnls.hpp: columns move from the zero set
// into the passive set (largest descent of |A y + b|^2 first), each time the
// unconstrained least squares on the passive columns is solved, and a step
// that would make a passive component negative is cut at the first one to
// reach zero, which goes back to the zero set. The unconstrained least
// squares comes first: the answer where it is nonnegative (the common case
// on the transition problems), else the start of the iterations.
#include "nnls.hpp"

#include <algorithm>
#include <vector>

#include <Eigen/Dense>

namespace tailsweep::engine::internal {

Eigen::VectorXd nonnegative_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int max_iterations) {
  const Eigen::Index k = A.cols();
  if (k == 0) return Eigen::VectorXd();  // no columns: nothing to solve (Eigen's decompositions need one)
  // The unconstrained (minimum-norm) least squares: where it is already
  // nonnegative it is a minimiser; otherwise its positive part and support
  // start the active-set iterations (fewer columns to move in).
  Eigen::VectorXd y = A.completeOrthogonalDecomposition().solve(-b);
  if (y.minCoeff() >= 0) return y;
  std::vector<bool> passive(static_cast<std::size_t>(k), false);
  for (Eigen::Index j = 0; j < k; ++j) {
    passive[j] = y(j) > 0;
    y(j) = std::max(y(j), 0.0);
  }
  // Gradient tolerance: a column enters only for a descent above round-off.
  const double tol = 1e-12 * std::max(1.0, A.cwiseAbs().maxCoeff()) * std::max(1.0, b.cwiseAbs().maxCoeff()) *
                     static_cast<double>(std::max<Eigen::Index>(A.rows(), k));
  std::vector<Eigen::Index> cols;
  for (int it = 0; it < max_iterations; ++it) {
    if (it > 0) {
      const Eigen::VectorXd w = -A.transpose() * (A * y + b);  // descent of |A y + b|^2 / 2
      Eigen::Index enter = -1;
      for (Eigen::Index j = 0; j < k; ++j)
        if (!passive[j] && w(j) > tol && (enter < 0 || w(j) > w(enter))) enter = j;
      if (enter < 0) break;
      passive[enter] = true;
    }
    for (int inner = 0; inner <= k; ++inner) {
      cols.clear();
      for (Eigen::Index j = 0; j < k; ++j)
        if (passive[j]) cols.push_back(j);
      if (cols.empty()) break;
      Eigen::MatrixXd Ap(A.rows(), static_cast<Eigen::Index>(cols.size()));
      for (std::size_t c = 0; c < cols.size(); ++c) Ap.col(static_cast<Eigen::Index>(c)) = A.col(cols[c]);
      const Eigen::VectorXd s = Ap.completeOrthogonalDecomposition().solve(-b);
      double alpha = 1.0;
      bool cut = false;
      for (std::size_t c = 0; c < cols.size(); ++c)
        if (s(static_cast<Eigen::Index>(c)) <= 0) {
          const double yi = y(cols[c]);
          alpha = std::min(alpha, yi / (yi - s(static_cast<Eigen::Index>(c))));
          cut = true;
        }
      if (!cut) {
        y.setZero();
        for (std::size_t c = 0; c < cols.size(); ++c) y(cols[c]) = s(static_cast<Eigen::Index>(c));
        break;
      }
      for (std::size_t c = 0; c < cols.size(); ++c) {
        const Eigen::Index j = cols[c];
        y(j) += alpha * (s(static_cast<Eigen::Index>(c)) - y(j));
        if (y(j) <= 0) {
          y(j) = 0;
          passive[j] = false;
        }
      }
    }
  }
  return y;
}

}  // namespace tailsweep::engine::internal
