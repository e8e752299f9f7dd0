// Gram updates M += A^T diag(w) A for matrices whose rows are zero beyond a
// prefix of the columns (private to the engine). The rows are taken in
// order of width (one past the last nonzero column), four at a time; each
// block updates only the leading block of M its widest row reaches, so the
// cost is about the sum over rows of width^2 / 2 instead of m n^2 / 2. The
// transition SQP orders its variables so that its path rows have this
// shape (transition_problem.hpp, time_order).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace tailsweep::engine::internal {

struct RowGroups {
  std::vector<Eigen::Index> order;  ///< row indices sorted by width
  std::vector<Eigen::Index> width;  ///< of each row (by index): one past its last nonzero column
  std::vector<double> peak;         ///< of each row (by index), its largest squared entry
};

/// The widths and order of A's rows (any A).
RowGroups group_rows(const Eigen::Ref<const Eigen::MatrixXd>& A);

/// Scratch of add_row_gram: the rows kept, scaled, each contiguous.
struct GramWork {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows;
  std::vector<Eigen::Index> width;
};

/// Lower triangle of M += A^T diag(w) A, w >= 0 (one weight per row of A),
/// with `g` = group_rows(A). A row whose every term w_r a_rc^2 lies below
/// `floor` is left out. The strict upper triangle of M is left as it was.
void add_row_gram(Eigen::MatrixXd& M, const Eigen::Ref<const Eigen::MatrixXd>& A, const RowGroups& g,
                  const Eigen::Ref<const Eigen::VectorXd>& w, GramWork& work, double floor = 0);

}  // namespace tailsweep::engine::internal
