// Gram updates M += A^T diag(w) A for matrices whose rows are zero beyond a
// prefix of the columns (private to the engine). The rows are sorted by
// width (one past the last nonzero column) and cut into a few runs of equal
// count; each run updates only the leading block its widest row reaches, so
// the cost is about the sum over runs of rows x width^2 instead of m n^2.
// The transition SQP orders its variables so that its path rows have this
// shape (transition_problem.hpp, time_order).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace tailsweep::engine::internal {

struct RowGroups {
  std::vector<Eigen::Index> order;  ///< row indices sorted by width
  std::vector<Eigen::Index> start;  ///< first position in `order` of each run, then the row count
  std::vector<Eigen::Index> width;  ///< columns of each run that may be nonzero (a prefix)
  std::vector<double> peak;         ///< of each row (by index), its largest squared entry
};

/// The runs of A's rows (any A; rows of full width form the last run).
RowGroups group_rows(const Eigen::Ref<const Eigen::MatrixXd>& A);

/// Lower triangle of M += A^T diag(w) A, w >= 0 (one weight per row of A),
/// with `g` = group_rows(A); `work` is resized to A's shape. A row whose
/// every term w_r a_rc^2 lies below `floor` is left out. The strict upper
/// triangle of M is left as it was.
void add_row_gram(Eigen::MatrixXd& M, const Eigen::Ref<const Eigen::MatrixXd>& A, const RowGroups& g,
                  const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::MatrixXd& work, double floor = 0);

}  // namespace tailsweep::engine::internal
