// A Gauss-Newton SQP on the single-shooting transition problem (private to
// the engine; docs/model.md section 6): the Hessian model 2 J_r^T J_r of the
// least-squares cost (in the slow tail with the exact second-order terms
// for a while) plus a Levenberg-Marquardt term, one dense QP per
// iteration over the linearised path constraints and the bounds, an l1
// merit function with a backtracking line search (a failed full step
// corrected once for the residuals' curvature along it: geodesic
// acceleration), stopped on first-order optimality and feasibility.
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "dense_qp.hpp"
#include "transition_problem.hpp"

namespace tailsweep::engine::internal {

struct SqpResult {
  std::vector<double> x;         ///< the last accepted iterate (the start if none)
  bool stationary = false;       ///< optimality below the tolerance, path constraints held
  double optimality = 0;         ///< optimality_measure at x
  int iterations = 0;            ///< QP subproblems solved
  int gradient_evaluations = 0;  ///< simulations with sensitivities
  int evaluations = 0;           ///< simulations in all
  bool pruned = false;           ///< stopped early: at its pace it could not end kMustGain below the bar
  bool joined = false;           ///< stopped within kSameBasin of a known answer
};

/// A start is pruned or abandoned once it cannot end at least this fraction
/// below the bar (the best converged objective of the case so far): it
/// could not replace the case's answer by more than the tolerance of the
/// restart test (a restart from an answer gains less than 0.1 %).
inline constexpr double kMustGain = 1e-3;

/// Two decision vectors of one layout this close lie in one basin: the
/// infinity norm of their difference in scaled commands (units of the
/// elevon bound and the static thrust limit), t_f relative to max(1, t_f
/// of a). Converged answers of one minimum lie within 1.9e-3 of each other
/// and those of different minima at least 0.19 apart, over every example
/// (docs/model.md section 6).
inline constexpr double kSameBasin = 3e-2;

/// Iterations over which the SQP measures its pace (pruning, crawl, tail).
inline constexpr int kPruneWindow = 5;
/// Damping (relative) and gain of a crawl, and the gain of a stall (crawls()).
inline constexpr double kCrawlDamping = 1.0, kCrawlGain = 1e-6, kStallGain = 1e-10;
/// Whether the SQP stops after an accepted step with damping `lambda`, the
/// costs of every iterate so far in `history` (the current one last): over
/// the last kPruneWindow iterations the cost gained less than kStallGain of
/// itself (a stall: round-off, at a kink of the clipped commands where the
/// optimality measure stays above its tolerance), or less than kCrawlGain
/// of itself while lambda exceeds kCrawlDamping (a crawl: the damping
/// outweighs the Gauss-Newton curvature).
bool crawls(const std::vector<double>& history, double lambda);
double basin_distance(const std::vector<double>& a, const std::vector<double>& b);

/// The geodesic acceleration of Levenberg-Marquardt (Transtrum and Sethna,
/// arXiv:1201.5885) for a QP step v = qp.d (in the QP's variable order,
/// `Jq` the residuals' Jacobian in that order) whose full step failed: the
/// residuals' second directional derivative along it,
/// r_vv = 2 (r(x + v) - r(x) - J v) from r0 = r(x) and r1 = r(x + v)
/// (exact for residuals quadratic along v; the trial point is simulated
/// anyway), gives the acceleration a = -N^-1 2 J^T r_vv, where N is the
/// QP's last normal matrix (qp.normal: the Hessian model plus the barrier
/// terms, which keep the active rows and bounds where the QP put them, to
/// first order). Returns v + a / 2, or an empty vector where
/// |a| > kGeodesicRatio |v| / 2 (the second-order model is then not to be
/// trusted) or the factor failed.
inline constexpr double kGeodesicRatio = 0.75;
Eigen::VectorXd geodesic_correction(const QpResult& qp, const Eigen::MatrixXd& Jq, const std::vector<double>& r0,
                                    const std::vector<double>& r1);

/// Runs from x (within the bounds) until optimality_measure <= the
/// problem's optimality_tolerance with every path constraint held, or the
/// iterate stalls (vanishing steps, or heavily damped steps that gain
/// nothing), or `max_evaluations` simulations or `time_left_s`
/// seconds are spent, or (`pruned`) the iterate's cost, feasible or not
/// (docs/solvers.md, "Pruning infeasible iterates too"), lies above
/// bar (1 - kMustGain) after at least kPruneAfter iterations, and its
/// decrease over the last kPruneWindow iterations, continued at the
/// same pace for at most kPruneHorizon more iterations (or to the iteration
/// limit), would not bring it there, or
/// (`joined`) an iterate comes within kSameBasin of one of `known`.
/// `curvature`: in the slow tail of a run below the bar, add the exact
/// second-order terms of the Lagrangian to the Gauss-Newton model for a
/// while (transition_sqp.cpp). Throws std::runtime_error if the simulation
/// diverges at the start.
SqpResult gauss_newton_sqp(const Problem& p, std::vector<double> x, int max_evaluations, double time_left_s,
                           double bar = std::numeric_limits<double>::infinity(),
                           const std::vector<std::vector<double>>& known = {}, bool curvature = true);

}  // namespace tailsweep::engine::internal
