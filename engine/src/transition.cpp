// The transition driver: NLopt SLSQP on the discretised problem, with one
// simulation shared by the objective and constraint callbacks of an
// iterate, then the result summary. Exceptions stop at the NLopt boundary.
#include "tailsweep/engine/transition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlopt.hpp>

#include "transition_problem.hpp"

namespace tailsweep::engine {
namespace {

using internal::Evaluation;
using internal::Problem;

/// The callbacks' shared state: the last iterate evaluated.
struct Context {
  const Problem* problem;
  std::vector<double> x;
  Evaluation eval;
  bool has_gradients = false;
  bool valid = false;
  int evaluations = 0;
  int gradient_evaluations = 0;
  double scale = 1.0;  ///< objective multiplier given to the optimiser

  const Evaluation& at(const double* xs, bool need_gradients) {
    const int n = problem->layout.size();
    const bool same = valid && std::equal(xs, xs + n, x.begin());
    if (!same || (need_gradients && !has_gradients)) {
      x.assign(xs, xs + n);
      internal::evaluate(*problem, x, need_gradients, eval);
      ++evaluations;
      if (need_gradients) ++gradient_evaluations;
      has_gradients = need_gradients;
      valid = true;
      if (!eval.finite) throw std::runtime_error("the simulation diverged (non-finite state)");
    }
    return eval;
  }
};

void terminal_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  const Evaluation& e = c->at(x, grad != nullptr);
  std::copy(e.terminal.begin(), e.terminal.begin() + m, result);
  if (grad) std::copy(e.terminal_jac.begin(), e.terminal_jac.begin() + static_cast<std::size_t>(m) * n, grad);
}

/// The barrier term mu phi(g) for each path constraint g <= 0: -log(-g),
/// continued by its second-order Taylor expansion for g > -delta.
struct Barrier {
  double value = 0;
  std::vector<double> gradient;
};

Barrier barrier(const Evaluation& e, double mu, unsigned n, bool with_gradient) {
  constexpr double kDelta = 1e-4;  // rad^2
  Barrier b;
  if (with_gradient) b.gradient.assign(n, 0.0);
  for (std::size_t i = 0; i < e.constraints.size(); ++i) {
    const double g = e.constraints[i];
    double phi, dphi;
    if (g < -kDelta) {
      phi = -std::log(-g);
      dphi = -1.0 / g;
    } else {
      const double d = g + kDelta;
      phi = -std::log(kDelta) + d / kDelta + d * d / (2 * kDelta * kDelta);
      dphi = 1.0 / kDelta + d / (kDelta * kDelta);
    }
    b.value += mu * phi;
    if (with_gradient)
      for (unsigned k = 0; k < n; ++k) b.gradient[k] += mu * dphi * e.constraint_jac[i * n + k];
  }
  return b;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  const Evaluation& e = c->at(x, grad != nullptr);
  const TransitionOptions& o = c->problem->options;
  const Barrier b = o.barrier ? barrier(e, o.barrier_weight, n, grad != nullptr) : Barrier{};
  if (grad)
    for (unsigned i = 0; i < n; ++i) grad[i] = c->scale * (e.cost_grad[i] + (o.barrier ? b.gradient[i] : 0.0));
  return c->scale * (e.cost + b.value);
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  const Evaluation& e = c->at(x, grad != nullptr);
  std::copy(e.constraints.begin(), e.constraints.begin() + m, result);
  if (grad) std::copy(e.constraint_jac.begin(), e.constraint_jac.begin() + static_cast<std::size_t>(m) * n, grad);
}

void summarise(const Problem& p, const std::vector<double>& x, TransitionResult& r) {
  r.commands = p.unpack(x);
  r.final_time = r.commands.final_time;
  r.trajectory = internal::simulate(p, x);
  r.target = p.setup.target;
  const Trajectory& t = r.trajectory;
  const model::State<double>& last = t.state.back();
  double err2 = 0;
  for (int j = 0; j < model::kStateSize; ++j)
    if (p.weights.terminal[j] > 0) err2 += (last[j] - r.target[j]) * (last[j] - r.target[j]);
  r.final_error = std::sqrt(err2);
  const double z0 = t.state.front()[model::kZ];
  r.dh_final = -(last[model::kZ] - z0);
  r.dh_max_loss = 0;
  for (std::size_t i = 0; i < t.time.size(); ++i) {
    r.dh_max_loss = std::max(r.dh_max_loss, t.state[i][model::kZ] - z0);
    r.alpha_in_max = std::max(r.alpha_in_max, std::abs(t.alpha_in[i]));
    r.alpha_out_max = std::max(r.alpha_out_max, std::abs(t.alpha_out[i]));
    r.q_max = std::max(r.q_max, std::abs(t.state[i][model::kQ]));
    r.tail_first = r.tail_first || t.state[i][model::kW] > 0;
  }
  Evaluation e;
  internal::evaluate(p, x, false, e);
  constexpr double kFeasibility = 1e-6;  // rad
  r.feasible = e.finite && std::all_of(r.trajectory.state.begin(), r.trajectory.state.end(), [&](const auto& s) {
    return s[model::kTheta] >= p.pitch_lo - kFeasibility && s[model::kTheta] <= p.pitch_hi + kFeasibility;
  });
  r.objective_value = e.cost;
}

/// Commands of `c` resampled onto n equal intervals (by interval midpoint).
Commands resample(const Commands& c, int n) {
  Commands out;
  out.final_time = c.final_time;
  const int nc = static_cast<int>(c.elevon.size());
  for (int k = 0; k < n; ++k) {
    const int j = std::min(nc - 1, static_cast<int>((k + 0.5) * nc / n));
    out.elevon.push_back(c.elevon[j]);
    out.thrust.push_back(c.thrust[j]);
  }
  return out;
}

/// One SLSQP solve of the discretised problem from `guess`; `elapsed`
/// counts the job's time so far (for the wall-time limit).
template <class Elapsed>
TransitionResult optimise(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup,
                          const Commands& guess, const Elapsed& elapsed) {
  TransitionResult r;
  try {
    const Problem p(v, o, setup);
    if (static_cast<int>(guess.elevon.size()) != o.intervals || static_cast<int>(guess.thrust.size()) != o.intervals)
      throw std::invalid_argument("warm start has " + std::to_string(guess.elevon.size()) + " intervals, the job " +
                                  std::to_string(o.intervals));
    std::vector<double> x = p.pack(guess);
    Context ctx{&p, {}, {}, false, false, 0, 0, 1.0};
    // SLSQP's line search fails on objectives of order 1e4 (a far guess):
    // hand it the objective relative to its value at the guess.
    ctx.scale = 1.0 / std::max(1.0, ctx.at(x.data(), false).cost);
    nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(x.size()));
    opt.set_lower_bounds(p.lower_bounds());
    opt.set_upper_bounds(p.upper_bounds());
    opt.set_min_objective(objective, &ctx);
    if (!o.barrier)
      opt.add_inequality_mconstraint(constraints, &ctx, std::vector<double>(p.constraint_count(), 1e-9));
    if (o.hard_terminal)
      opt.add_equality_mconstraint(terminal_constraints, &ctx, std::vector<double>(p.terminal_index.size(), 1e-8));
    opt.set_ftol_rel(o.tolerance);
    opt.set_xtol_rel(1e-10);
    opt.set_maxeval(o.max_iterations);
    opt.set_maxtime(std::max(o.time_limit_s - elapsed(), 1e-3));
    double cost = 0;
    nlopt::result nr = nlopt::FAILURE;
    std::string stop_message;
    try {
      nr = opt.optimize(x, cost);
    } catch (const nlopt::roundoff_limited&) {
      nr = nlopt::ROUNDOFF_LIMITED;
      stop_message = "optimiser stopped on round-off";
    } catch (const std::runtime_error& e) {  // includes the callbacks' own, rethrown by NLopt
      nr = nlopt::FAILURE;
      const std::string what = e.what();
      stop_message = what == "nlopt failure" ? "SLSQP found no descent step" : what;
    }
    summarise(p, x, r);
    r.iterations = ctx.gradient_evaluations;
    r.evaluations = ctx.evaluations;
    const bool reached = r.final_error <= o.target_tolerance;
    const bool optimiser_ok = nr == nlopt::SUCCESS || nr == nlopt::FTOL_REACHED || nr == nlopt::XTOL_REACHED ||
                              nr == nlopt::STOPVAL_REACHED || nr == nlopt::ROUNDOFF_LIMITED;
    // Status by precedence: time limit, a violated path bound, an optimiser
    // that did not finish, a missed target. The message lists every reason.
    std::vector<std::string> why;
    if (nr == nlopt::MAXTIME_REACHED) why.push_back("wall-time limit of " + std::to_string(o.time_limit_s) + " s reached");
    if (!r.feasible) why.push_back("a pitch path bound is violated at the answer");
    if (!reached) {
      std::ostringstream t;
      t << "target not reached: final error " << r.final_error << " above " << o.target_tolerance;
      why.push_back(t.str());
    }
    if (nr == nlopt::MAXEVAL_REACHED) why.push_back("iteration limit of " + std::to_string(o.max_iterations) + " reached");
    else if (!optimiser_ok && nr != nlopt::MAXTIME_REACHED)
      why.push_back("optimiser stopped without convergence (" + (stop_message.empty() ? std::string("SLSQP failure") : stop_message) + ")");
    if (nr == nlopt::MAXTIME_REACHED) r.status = TransitionStatus::kTimeLimit;
    else if (!r.feasible) r.status = TransitionStatus::kInfeasible;
    else if (!optimiser_ok || !reached) r.status = TransitionStatus::kNotConverged;
    else r.status = TransitionStatus::kConverged;
    std::ostringstream m;
    for (std::size_t i = 0; i < why.size(); ++i) m << (i ? "; " : "") << why[i];
    r.message = m.str();
  } catch (const std::exception& e) {
    r.status = TransitionStatus::kError;
    r.message = e.what();
  }
  return r;
}

}  // namespace

TransitionResult solve_transition(const model::Vehicle& v, const TransitionOptions& o, const Commands* warm_start) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  TransitionResult r;
  if (const std::string e = o.validate(); !e.empty()) {
    r.status = TransitionStatus::kError;
    r.message = e;
    return r;
  }
  TransitionSetup setup;
  try {
    setup = transition_setup(v, o);  // target and start trims, once for both solves
  } catch (const std::exception& e) {
    r.status = TransitionStatus::kError;
    r.message = e.what();
    r.wall_s = elapsed();
    return r;
  }
  // Coarse first solve: the same step size on fewer intervals.
  std::optional<Commands> coarse_guess;
  int coarse_iterations = 0, coarse_evaluations = 0;
  const int coarse = o.coarse_intervals.value_or(objective_info(o.objective).coarse_intervals);
  if (!warm_start && coarse > 0 && coarse < o.intervals) {
    TransitionOptions oc = o;
    oc.intervals = coarse;
    oc.substeps = std::max(1, static_cast<int>(std::lround(double(o.intervals) * o.substeps / oc.intervals)));
    oc.time_limit_s = 0.5 * o.time_limit_s;
    const TransitionResult c = optimise(v, oc, setup, resample(setup.guess, coarse), elapsed);
    coarse_iterations = c.iterations;
    coarse_evaluations = c.evaluations;
    if (c.status != TransitionStatus::kError) coarse_guess = resample(c.commands, o.intervals);
  }
  r = optimise(v, o, setup, warm_start ? *warm_start : (coarse_guess ? *coarse_guess : setup.guess), elapsed);
  r.iterations += coarse_iterations;
  r.evaluations += coarse_evaluations;
  r.wall_s = elapsed();
  return r;
}

}  // namespace tailsweep::engine
