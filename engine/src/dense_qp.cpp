// Primal-dual interior point with Mehrotra's predictor-corrector for the
// dense QP of dense_qp.hpp. Slacks s = b - A d, s_lo = d - lo, s_hi = hi - d,
// all kept positive; the Newton system is reduced to the n x n normal
// equations (H + A^T diag(z/s) A + diag(z_lo/s_lo + z_hi/s_hi)) dd = rhs
// (the rows' part skipping their trailing zeros, row_gram.hpp),
// factored by Cholesky once per iteration and solved twice (predictor,
// corrector). The factorisation is Eigen's unblocked LLT kernel: at the
// transition QP's size (41 variables) it takes half the time of Eigen::LLT,
// which factors in blocks from 32 variables on.
#include "dense_qp.hpp"
#include "row_gram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace tailsweep::engine::internal {
namespace {

constexpr double kNegligible = 1e-14;

/// Largest step in (0, 1] keeping v + a dv >= 0.
double max_step(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
  double a = 1.0;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (dv(i) < 0) a = std::min(a, -v(i) / dv(i));
  return a;
}

}  // namespace

QpResult solve_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
                  const Eigen::VectorXd& b, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                  double tolerance, int max_iterations) {
  const Eigen::Index n = g.size(), m = b.size();
  const double total = static_cast<double>(m + 2 * n);
  QpResult out;
  // Start: d at the box centre clipped, slacks at least 1, multipliers 1
  // (the residuals of an infeasible start are driven to zero as it goes).
  Eigen::VectorXd d = (0.5 * (lo + hi)).cwiseMax(lo).cwiseMin(hi);
  Eigen::VectorXd s = (b - A * d).cwiseMax(1.0), z = Eigen::VectorXd::Ones(m);
  Eigen::VectorXd sl = (d - lo).cwiseMax(1.0), zl = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd su = (hi - d).cwiseMax(1.0), zu = Eigen::VectorXd::Ones(n);
  const double scale_d = 1.0 + g.lpNorm<Eigen::Infinity>();
  const double scale_p = 1.0 + std::max(b.size() ? b.lpNorm<Eigen::Infinity>() : 0.0,
                                        std::max(lo.lpNorm<Eigen::Infinity>(), hi.lpNorm<Eigen::Infinity>()));
  double best_primal = std::numeric_limits<double>::infinity();
  int stalled = 0;
  Eigen::MatrixXd M(n, n);
  GramWork gram;
  const RowGroups groups = group_rows(A);
  // Rows whose every term lies below round-off of H's smallest diagonal
  // entry (inactive rows late in the iteration) are left out of M.
  const double floor = kNegligible * (n > 0 ? H.diagonal().minCoeff() : 0.0);
  Eigen::MatrixXd& L = out.normal;  // N's Cholesky factor, in its lower triangle
  // Every vector of the iteration, allocated once (the products go to their
  // own vectors first, as Eigen's temporaries would: the same arithmetic).
  Eigen::VectorXd rd(n), rp(m), rl(n), ru(n), Hd(n), Atz(n), Ad(m), weight(m), scaled(m), rhs(n), Atx(n);
  Eigen::VectorXd dd(n), ds(m), dz(m), dsl(n), dzl(n), dsu(n), dzu(n), c(m), cl(n), cu(n);
  for (int it = 0; it < max_iterations; ++it) {
    out.iterations = it;
    Hd.noalias() = H * d;
    Atz.noalias() = A.transpose() * z;
    rd = Hd + g + Atz - zl + zu;
    Ad.noalias() = A * d;
    rp = Ad + s - b;
    rl = d - sl - lo;
    ru = d + su - hi;
    const double mu = (s.dot(z) + sl.dot(zl) + su.dot(zu)) / total;
    const double primal =
        std::max({rp.size() ? rp.lpNorm<Eigen::Infinity>() : 0.0, rl.lpNorm<Eigen::Infinity>(), ru.lpNorm<Eigen::Infinity>()});
    if (rd.lpNorm<Eigen::Infinity>() <= tolerance * scale_d && primal <= tolerance * scale_p && mu <= tolerance) {
      out.status = QpResult::Status::kSolved;
      break;
    }
    // Infeasible: the primal residual no longer falls while the
    // complementarity has (the multipliers grow instead).
    if (primal < 0.5 * best_primal) {
      best_primal = primal;
      stalled = 0;
    } else if (primal > tolerance * scale_p && ++stalled >= 10 && mu < 1e-6 * primal) {
      out.status = QpResult::Status::kInfeasible;
      break;
    }
    M = H;
    weight = z.cwiseQuotient(s);
    add_row_gram(M, A, groups, weight, gram, floor);
    M.diagonal() += zl.cwiseQuotient(sl) + zu.cwiseQuotient(su);
    L = M;  // the kernel reads and writes the lower triangle only
    out.normal_ok = Eigen::internal::llt_inplace<double, Eigen::Lower>::unblocked(L) < 0;
    if (!out.normal_ok) break;
    // Newton direction for complementarity targets rc, rcl, rcu (s z - target).
    const auto direction = [&](const Eigen::VectorXd& rc, const Eigen::VectorXd& rcl, const Eigen::VectorXd& rcu) {
      scaled = (z.cwiseProduct(rp) - rc).cwiseQuotient(s);
      Atx.noalias() = A.transpose() * scaled;
      rhs = -rd - Atx - (rcl + zl.cwiseProduct(rl)).cwiseQuotient(sl) + (rcu - zu.cwiseProduct(ru)).cwiseQuotient(su);
      dd = rhs;
      out.solve_normal(dd);
      Ad.noalias() = A * dd;
      ds = -rp - Ad;
      dz = (-rc - z.cwiseProduct(ds)).cwiseQuotient(s);
      dsl = dd + rl;
      dzl = (-rcl - zl.cwiseProduct(dsl)).cwiseQuotient(sl);
      dsu = -ru - dd;
      dzu = (-rcu - zu.cwiseProduct(dsu)).cwiseQuotient(su);
    };
    // Predictor (affine scaling).
    c = s.cwiseProduct(z);
    cl = sl.cwiseProduct(zl);
    cu = su.cwiseProduct(zu);
    direction(c, cl, cu);
    const double ap = std::min({max_step(s, ds), max_step(sl, dsl), max_step(su, dsu)});
    const double ad = std::min({max_step(z, dz), max_step(zl, dzl), max_step(zu, dzu)});
    const double mu_aff = ((s + ap * ds).dot(z + ad * dz) + (sl + ap * dsl).dot(zl + ad * dzl) +
                           (su + ap * dsu).dot(zu + ad * dzu)) / total;
    const double sigma = std::pow(mu_aff / mu, 3);
    // Corrector: centring plus the second-order term of the predictor.
    c = s.cwiseProduct(z) + ds.cwiseProduct(dz) - Eigen::VectorXd::Constant(m, sigma * mu);
    cl = sl.cwiseProduct(zl) + dsl.cwiseProduct(dzl) - Eigen::VectorXd::Constant(n, sigma * mu);
    cu = su.cwiseProduct(zu) + dsu.cwiseProduct(dzu) - Eigen::VectorXd::Constant(n, sigma * mu);
    direction(c, cl, cu);
    constexpr double kFraction = 0.995;  // of the step to the boundary
    // One step length for primal and dual (H couples them in the dual residual).
    const double step_p = std::min(1.0, kFraction * std::min({max_step(s, ds), max_step(sl, dsl), max_step(su, dsu),
                                                             max_step(z, dz), max_step(zl, dzl), max_step(zu, dzu)}));
    const double step_d = step_p;
    d += step_p * dd;
    s += step_p * ds;
    sl += step_p * dsl;
    su += step_p * dsu;
    z += step_d * dz;
    zl += step_d * dzl;
    zu += step_d * dzu;
    out.iterations = it + 1;
  }
  out.d = d;
  out.z = z;
  out.z_lo = zl;
  out.z_hi = zu;
  return out;
}

void QpResult::solve_normal(Eigen::VectorXd& v) const {
  normal.triangularView<Eigen::Lower>().solveInPlace(v);
  normal.triangularView<Eigen::Lower>().adjoint().solveInPlace(v);
}

}  // namespace tailsweep::engine::internal
