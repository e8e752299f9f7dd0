// Forward-mode AD scalar used to take exact derivatives of the model:
// Eigen's AutoDiffScalar with a fixed-size derivative vector (no heap).
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace tailsweep::model {

/// Scalar carrying N partial derivatives.
template <int N>
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

}  // namespace tailsweep::model
