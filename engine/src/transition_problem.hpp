// The discretised transition problem (private to the engine): decision
// vector, simulation with forward sensitivities through RK4, cost and path
// constraints with their exact gradients.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "tailsweep/engine/transition.hpp"

namespace tailsweep::engine::internal {

/// Decision vector layout, scaled to O(1): x[k] = de_k / de_max,
/// x[n + k] = T_k / T_scale, x[2n] = t_f (s).
struct Layout {
  int n = 0;                ///< intervals
  int substeps = 0;         ///< RK4 steps per interval
  double elevon_scale = 0;  ///< rad per unit
  double thrust_scale = 0;  ///< N per unit
  int size() const { return 2 * n + 1; }
  /// RK4 steps: n * substeps, plus one step of length tau per interval in
  /// `delay` mode (the delayed command switches on a step boundary).
  int steps = 0;
};

/// Everything one evaluation needs, fixed for a job.
struct Problem {
  const model::Vehicle* vehicle = nullptr;
  TransitionOptions options;
  ObjectiveWeights weights;
  TransitionSetup setup;
  Layout layout;
  double pitch_lo = 0, pitch_hi = 0;  ///< path bounds on theta actually applied, rad

  /// `setup` from transition_setup(v, o) (trims: computed once per job).
  Problem(const model::Vehicle& v, const TransitionOptions& o, TransitionSetup setup);
  /// Path constraints after every sub-step: the pitch bound
  /// (theta - mid)^2 - half^2 <= 0 (rows 0..steps-1), then the thrust
  /// command within the current limit, (T_cmd - T_max(-w)) / T_scale <= 0.
  int constraint_count() const { return 2 * layout.steps; }
  /// State components with a terminal weight (the target's components).
  std::vector<int> terminal_index;
  std::vector<double> lower_bounds() const;
  std::vector<double> upper_bounds() const;
  std::vector<double> pack(const Commands& c) const;
  Commands unpack(const std::vector<double>& x) const;
};

/// One simulation of x: cost, constraints (<= 0) and, when asked, their
/// gradients (cost_grad[size], constraint_jac[m][size] row-major).
struct Evaluation {
  double cost = 0;
  std::vector<double> cost_grad;
  std::vector<double> constraints;
  std::vector<double> constraint_jac;
  /// Final-state error X_j(t_f) - X_f,j of each weighted component j
  /// (terminal_index), and its Jacobian, row-major.
  std::vector<double> terminal;
  std::vector<double> terminal_jac;
  /// The cost as least squares plus a linear part (docs/model.md eq. 6.1):
  /// cost = |residuals|^2 + linear, linear = W_t t_f. The residuals, each
  /// with the square root of its weight, in order: the weighted final-state
  /// errors (terminal_index), the three accelerations at t_f, the altitude
  /// change after every sub-step (times sqrt(W_h h)), the elevon then thrust
  /// differences of neighbouring intervals, the thrust per interval (effort).
  /// Filled only when asked; residual_jac (row-major, [residuals][size])
  /// with the gradients.
  std::vector<double> residuals;
  std::vector<double> residual_jac;
  double linear = 0;
  bool finite = true;
};

/// Simulates and evaluates. `with_gradients`: fill the gradient arrays;
/// `with_residuals`: also the least-squares residuals (and, with the
/// gradients, their Jacobian).
void evaluate(const Problem& p, const std::vector<double>& x, bool with_gradients, Evaluation& out,
              bool with_residuals = false);

/// The decision vector's variables in time order: t_f, then the elevon and
/// thrust of each interval. A path row (which depends on t_f and on the
/// intervals begun by its time) is zero beyond a prefix of this order.
std::vector<int> time_order(const Layout& L);

/// How curvature() treats a thrust command on its limit, the kink of the
/// command's clip: kAcross differences across it (a stiff curvature that
/// holds the command at the limit: what the SQP's steps need, docs/solvers.md),
/// kFeasibleSide on the side below the limit (the smooth problem's Hessian:
/// what the sensitivities' KKT system needs).
enum class Kink { kAcross, kFeasibleSide };

/// The second-order terms of the Lagrangian Hessian that the Gauss-Newton
/// model 2 J_r^T J_r leaves out: the Hessian of
///   sum_r residual_weights[r] residual_r(x) + sum_j multipliers[j] c_j(x)
/// (residuals and path rows in Evaluation's order; for the cost's Hessian
/// the weights are 2 residual_r), size x size in the decision vector's order
/// and scaling. The RK4 chain's part by the second-order adjoint, the local
/// second derivatives by forward differences of the exact AD Jacobians.
void curvature(const Problem& p, const std::vector<double>& x, const std::vector<double>& residual_weights,
               const std::vector<double>& multipliers, Kink kink, Eigen::MatrixXd& out);

/// First-order optimality of x (docs/model.md section 6): the projected
/// gradient of the Lagrangian with nonnegative least-squares multipliers of the active
/// path constraints, infinity norm over the scaled variables, relative to
/// max(1, |cost|). `grad`: the gradient of `cost` at x (e's cost gradient,
/// or it plus the barrier's); +inf if a path constraint is violated.
double optimality_measure(const Problem& p, const std::vector<double>& x, const Evaluation& e,
                          const std::vector<double>& grad, double cost);

/// Simulates x and records the trajectory at every sub-step.
Trajectory simulate(const Problem& p, const std::vector<double>& x);

}  // namespace tailsweep::engine::internal
