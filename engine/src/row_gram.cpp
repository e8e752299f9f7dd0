// Grouped Gram updates of row_gram.hpp.
#include "row_gram.hpp"

#include <algorithm>
#include <cmath>

namespace tailsweep::engine::internal {

RowGroups group_rows(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  // Six runs: on the transition QP (about 110 rows of 41 columns) they
  // bring the update within a fifth of the ideal row-by-row cost.
  constexpr Eigen::Index kRuns = 6;
  const Eigen::Index m = A.rows(), n = A.cols();
  std::vector<Eigen::Index> width(static_cast<std::size_t>(m));
  for (Eigen::Index r = 0; r < m; ++r) {
    Eigen::Index c = n;
    while (c > 0 && A(r, c - 1) == 0.0) --c;
    width[static_cast<std::size_t>(r)] = c;
  }
  RowGroups g;
  g.order.resize(static_cast<std::size_t>(m));
  for (Eigen::Index r = 0; r < m; ++r) g.order[static_cast<std::size_t>(r)] = r;
  std::stable_sort(g.order.begin(), g.order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return width[static_cast<std::size_t>(a)] < width[static_cast<std::size_t>(b)];
  });
  for (Eigen::Index k = 0; k < kRuns; ++k) {
    const Eigen::Index lo = k * m / kRuns, hi = (k + 1) * m / kRuns;
    if (hi == lo) continue;
    g.start.push_back(lo);
    g.width.push_back(width[static_cast<std::size_t>(g.order[static_cast<std::size_t>(hi - 1)])]);
  }
  g.start.push_back(m);
  g.peak.resize(static_cast<std::size_t>(m));
  for (Eigen::Index r = 0; r < m; ++r) g.peak[static_cast<std::size_t>(r)] = n > 0 ? A.row(r).cwiseAbs2().maxCoeff() : 0.0;
  return g;
}

void add_row_gram(Eigen::MatrixXd& M, const Eigen::Ref<const Eigen::MatrixXd>& A, const RowGroups& g,
                  const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::MatrixXd& work, double floor) {
  work.resize(A.rows(), A.cols());
  for (std::size_t i = 0; i + 1 < g.start.size(); ++i) {
    const Eigen::Index r0 = g.start[i], cols = g.width[i];
    Eigen::Index count = 0;  // rows of the run kept, packed from r0
    for (Eigen::Index k = r0; k < g.start[i + 1]; ++k) {
      const Eigen::Index r = g.order[static_cast<std::size_t>(k)];
      if (w(r) * g.peak[static_cast<std::size_t>(r)] < floor) continue;
      work.row(r0 + count++) = std::sqrt(w(r)) * A.row(r);
    }
    if (cols > 0 && count > 0)
      M.topLeftCorner(cols, cols).selfadjointView<Eigen::Lower>().rankUpdate(work.block(r0, 0, count, cols).transpose());
  }
}

}  // namespace tailsweep::engine::internal
