// Nonnegative least squares (private to the engine): min |A y + b|_2 over
// y >= 0, by the active-set method of Lawson and Hanson. Sized for the
// multiplier estimates of the transition's optimality measure (tens of
// rows and columns).
#pragma once

#include <Eigen/Core>

namespace tailsweep::engine::internal {

/// The minimiser y >= 0 of |A y + b|_2 (A: m x k, b: m). At most
/// `max_iterations` outer iterations (each frees one column); columns that
/// are (numerically) linearly dependent on the free ones are solved by a
/// complete orthogonal decomposition, so rank-deficient A is accepted.
Eigen::VectorXd nonnegative_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int max_iterations);

}  // namespace tailsweep::engine::internal
