// Gram updates of row_gram.hpp.
#include "row_gram.hpp"

#include <algorithm>
#include <cmath>

namespace tailsweep::engine::internal {

RowGroups group_rows(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  const Eigen::Index m = A.rows(), n = A.cols();
  RowGroups g;
  g.width.resize(static_cast<std::size_t>(m));
  g.peak.resize(static_cast<std::size_t>(m));
  g.order.resize(static_cast<std::size_t>(m));
  for (Eigen::Index r = 0; r < m; ++r) {
    Eigen::Index c = n;
    while (c > 0 && A(r, c - 1) == 0.0) --c;
    g.width[static_cast<std::size_t>(r)] = c;
    g.peak[static_cast<std::size_t>(r)] = c > 0 ? A.row(r).head(c).cwiseAbs2().maxCoeff() : 0.0;
    g.order[static_cast<std::size_t>(r)] = r;
  }
  std::stable_sort(g.order.begin(), g.order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return g.width[static_cast<std::size_t>(a)] < g.width[static_cast<std::size_t>(b)];
  });
  return g;
}

void add_row_gram(Eigen::MatrixXd& M, const Eigen::Ref<const Eigen::MatrixXd>& A, const RowGroups& g,
                  const Eigen::Ref<const Eigen::VectorXd>& w, GramWork& work, double floor) {
  // The rows kept, scaled by sqrt(w), in width order (each contiguous).
  work.rows.resize(A.rows(), A.cols());
  std::vector<Eigen::Index>& width = work.width;
  width.clear();
  for (const Eigen::Index r : g.order) {
    const Eigen::Index c = g.width[static_cast<std::size_t>(r)];
    if (c == 0 || w(r) * g.peak[static_cast<std::size_t>(r)] < floor) continue;
    const Eigen::Index k = static_cast<Eigen::Index>(width.size());
    work.rows.row(k).head(c) = std::sqrt(w(r)) * A.row(r).head(c);
    width.push_back(c);
  }
  // Blocks of four rows update column j of the lower triangle down to the
  // block's widest row (the last); the narrower rows' entries beyond their
  // width are zeros.
  const Eigen::Index count = static_cast<Eigen::Index>(width.size()), ld = M.rows();
  double* m = M.data();
  Eigen::Index q = 0;
  for (; q + 4 <= count; q += 4) {
    const Eigen::Index cols = width[static_cast<std::size_t>(q + 3)];
    for (Eigen::Index k = q; k < q + 3; ++k) {  // the narrower rows zeroed out to the block's width
      const Eigen::Index own = width[static_cast<std::size_t>(k)];
      work.rows.row(k).segment(own, cols - own).setZero();
    }
    const double *b0 = &work.rows(q, 0), *b1 = &work.rows(q + 1, 0), *b2 = &work.rows(q + 2, 0), *b3 = &work.rows(q + 3, 0);
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double c0 = b0[j], c1 = b1[j], c2 = b2[j], c3 = b3[j];
      double* col = m + j * ld;
      for (Eigen::Index i = j; i < cols; ++i) col[i] += b0[i] * c0 + b1[i] * c1 + b2[i] * c2 + b3[i] * c3;
    }
  }
  for (; q < count; ++q) {
    const Eigen::Index cols = width[static_cast<std::size_t>(q)];
    const double* b0 = &work.rows(q, 0);
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double c0 = b0[j];
      double* col = m + j * ld;
      for (Eigen::Index i = j; i < cols; ++i) col[i] += b0[i] * c0;
    }
  }
}

}  // namespace tailsweep::engine::internal
