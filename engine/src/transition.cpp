// The transition driver: the Gauss-Newton SQP (transition_sqp.cpp) on the
// discretised problem, then, where it stops short of first-order
// optimality (or for the barrier and hard-terminal forms), NLopt SLSQP with
// one simulation shared by the objective and constraint callbacks of an
// iterate, stopped on first-order optimality (restarted while it is not
// met); a multi-start search over guesses, then the result summary.
// Exceptions stop at the NLopt boundary.
#include "tailsweep/engine/transition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlopt.hpp>

#include "tailsweep/model/dynamics.hpp"
#include "tailsweep/model/units.hpp"
#include "transition_problem.hpp"
#include "transition_sqp.hpp"
#include "trim_search.hpp"

namespace tailsweep::engine {
namespace {

using internal::Evaluation;
using internal::Problem;
using internal::optimality_measure;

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
  /// First-order optimality reached at an iterate: its x, to stop there.
  std::optional<std::vector<double>> stationary;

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

/// Over the pitch rows (the first `pitch_rows` constraints) only.
Barrier barrier(const Evaluation& e, std::size_t pitch_rows, double mu, unsigned n, bool with_gradient) {
  constexpr double kDelta = 1e-4;  // rad^2
  Barrier b;
  if (with_gradient) b.gradient.assign(n, 0.0);
  for (std::size_t i = 0; i < pitch_rows; ++i) {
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
  const Barrier b = o.barrier ? barrier(e, c->problem->layout.steps, o.barrier_weight, n, grad != nullptr) : Barrier{};
  if (grad) {
    std::vector<double> g(n);
    for (unsigned i = 0; i < n; ++i) g[i] = e.cost_grad[i] + (o.barrier ? b.gradient[i] : 0.0);
    for (unsigned i = 0; i < n; ++i) grad[i] = c->scale * g[i];
    // Stop where first-order optimality holds, not on a small step.
    if (optimality_measure(*c->problem, c->x, e, g, e.cost + b.value) <= o.optimality_tolerance) {
      c->stationary = c->x;
      throw nlopt::forced_stop();
    }
  }
  return c->scale * (e.cost + b.value);
}

/// The last m path constraints (all of them, or with the barrier the thrust rows).
void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  const Evaluation& e = c->at(x, grad != nullptr);
  const std::size_t first = e.constraints.size() - m;
  std::copy(e.constraints.begin() + first, e.constraints.end(), result);
  if (grad) std::copy(e.constraint_jac.begin() + first * n, e.constraint_jac.end(), grad);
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
  // Equilibrium on arrival: the model's accelerations in the final state
  // with the realised actuators, which are held after t_f.
  const model::State<double> rates = model::state_rates(*p.vehicle, last, t.thrust.back(), t.elevon.back());
  r.final_accel = std::hypot(rates[model::kU], rates[model::kW]);
  r.final_pitch_accel = std::abs(rates[model::kQ]);
  Evaluation e;
  internal::evaluate(p, x, false, e);
  constexpr double kFeasibility = 1e-6;  // rad
  r.feasible = e.finite && std::all_of(r.trajectory.state.begin(), r.trajectory.state.end(), [&](const auto& s) {
    return s[model::kTheta] >= p.pitch_lo - kFeasibility && s[model::kTheta] <= p.pitch_hi + kFeasibility;
  });
  // Thrust commands within the limit (rows steps.. of the constraints, scaled).
  r.feasible = r.feasible && std::all_of(e.constraints.begin() + p.layout.steps, e.constraints.end(),
                                         [](double g) { return g <= 1e-6; });
  r.objective_value = e.cost;
}

/// The optimiser's objective at x (cost plus barrier) and its first-order
/// optimality measure.
std::pair<double, double> objective_and_optimality(const Problem& p, const std::vector<double>& x) {
  Evaluation e;
  internal::evaluate(p, x, true, e);
  if (!e.finite) return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const unsigned n = static_cast<unsigned>(x.size());
  const Barrier b = p.options.barrier ? barrier(e, p.layout.steps, p.options.barrier_weight, n, true) : Barrier{};
  std::vector<double> g = e.cost_grad;
  if (p.options.barrier)
    for (unsigned i = 0; i < n; ++i) g[i] += b.gradient[i];
  const double f = e.cost + b.value;
  return {f, optimality_measure(p, x, e, g, f)};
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

/// At most this many fresh SLSQP runs from the last answer while
/// first-order optimality is not met (each resets its quasi-Newton Hessian).
constexpr int kMaxRestarts = 20;
constexpr double kSettled = 1e-6;
/// The SLSQP runs that continue an SQP answer short of optimality stop
/// after this many evaluations in all (not converged). On
/// static-vs-dynamic the continuations that converge take 13 to 425
/// gradient evaluations (about 1.5 evaluations each); the ones beyond
/// crawl (optimality 8 to 17 after 1300 to 2000 gradient evaluations) and
/// ended at the 3000-evaluation limit, not converged. 1000 keeps every
/// answer of the examples on four seeds and saves 8 % of the sweep's
/// gradient evaluations; 500 loses backward J2 from (5, -10).
constexpr int kContinuation = 1000;

/// What lets a solve stop before it converges: the best converged
/// objective of the case so far, and the answers (decision vectors of the
/// solve's layout) of earlier starts.
struct Guards {
  double bar = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> basins;
};

/// A solve where its Gauss-Newton SQP left it (the SLSQP-only forms: at
/// its guess, the SQP not tried).
struct SqpStop {
  std::vector<double> x;
  Evaluation at_x;          ///< x simulated without gradients (where open())
  int evaluations = 0, gradient_evaluations = 0;
  bool tried = false;       ///< the SQP ran
  bool stationary = false;  ///< it ended first-order optimal
  bool pruned = false;      ///< it could not end kMustGain below its bar
  bool joined = false;      ///< it stopped in the basin of one of its guards' answers
  /// Short of optimality, neither pruned nor joined: SLSQP continues it
  /// unless its objective is above a bar by then (finish()).
  bool open() const { return tried && !stationary && !pruned && !joined; }
};

/// The seconds left of the job's wall-time limit (at least 1 ms).
template <class Elapsed>
double time_left(const TransitionOptions& o, const Elapsed& elapsed) {
  return std::max(o.time_limit_s - elapsed(), 1e-3);
}

/// The Gauss-Newton SQP of `p` from `guess`, where the options use it;
/// `curvature` as gauss_newton_sqp's.
template <class Elapsed>
SqpStop run_sqp(const Problem& p, const Commands& guess, const Elapsed& elapsed, const Guards& guards,
                bool curvature) {
  const TransitionOptions& o = p.options;
  if (static_cast<int>(guess.elevon.size()) != o.intervals || static_cast<int>(guess.thrust.size()) != o.intervals)
    throw std::invalid_argument("warm start has " + std::to_string(guess.elevon.size()) + " intervals, the job " +
                                std::to_string(o.intervals));
  SqpStop st;
  st.x = p.pack(guess);
  st.tried = o.solver == TransitionSolver::kGaussNewton && !o.barrier && !o.hard_terminal;
  if (!st.tried) return st;
  internal::SqpResult s = internal::gauss_newton_sqp(p, std::move(st.x), o.max_iterations, time_left(o, elapsed),
                                                     guards.bar, guards.basins, curvature);
  st.x = std::move(s.x);
  st.evaluations = s.evaluations;
  st.gradient_evaluations = s.gradient_evaluations;
  st.stationary = s.stationary;
  st.pruned = s.pruned;
  st.joined = s.joined;
  if (st.open()) {
    internal::evaluate(p, st.x, false, st.at_x);
    ++st.evaluations;
    if (!st.at_x.finite) throw std::runtime_error("the simulation diverged (non-finite state)");
  }
  return st;
}

/// A failed solve: status error, `e`'s message.
TransitionResult error_result(const std::exception& e) {
  TransitionResult r;
  r.status = TransitionStatus::kError;
  r.message = e.what();
  return r;
}

/// The solve finished from where its SQP stopped: SLSQP solves of the
/// discretised problem from the SQP's answer, restarted until first-order
/// optimality holds (the SLSQP-only forms: from the guess); `elapsed`
/// counts the job's time so far (for the wall-time limit). An SQP stop
/// short of optimality that was pruned, joined an earlier basin, or whose
/// objective cannot end kMustGain below `bar` is abandoned (no SLSQP
/// continuation), not converged. Without `continuation` (coarse first
/// solves) the SQP's stop is the answer, short of optimality or not.
template <class Elapsed>
TransitionResult finish(const Problem& p, SqpStop st, const Elapsed& elapsed, double bar, bool continuation) {
  const TransitionOptions& o = p.options;
  TransitionResult r;
  try {
    std::vector<double> x = std::move(st.x);
    Context ctx{&p, {}, {}, false, false, st.evaluations, st.gradient_evaluations, 1.0, std::nullopt};
    if (st.open()) {  // its simulation at x serves SLSQP's first call
      ctx.x = x;
      ctx.eval = std::move(st.at_x);
      ctx.valid = true;
    }
    nlopt::result nr = nlopt::FAILURE;
    std::string stop_message;
    double previous = std::numeric_limits<double>::infinity();
    bool settled = false;  // restarts gained less than kSettled of the objective
    int quiet = 0;         // fresh runs in a row that gained less than kSettled
    const bool sqp_done = st.stationary;
    const bool abandoned =
        st.tried && !sqp_done && (st.pruned || st.joined || ctx.eval.cost > bar * (1 - internal::kMustGain));
    if (abandoned)
      stop_message = st.joined ? "abandoned: it joined an earlier start's basin"
                               : "abandoned: it cannot end 0.1 % below a better start's objective";
    // SLSQP continuing the SQP's answer gets at most kContinuation evaluations.
    const int limit = st.tried ? std::min(o.max_iterations, ctx.evaluations + kContinuation) : o.max_iterations;
    for (int run = 0; run <= kMaxRestarts && !sqp_done && !abandoned && (continuation || !st.tried); ++run) {
      // SLSQP's line search fails on objectives of order 1e4 (a far guess):
      // hand it the objective relative to its value where the run starts.
      ctx.scale = 1.0 / std::max(1.0, ctx.at(x.data(), false).cost);
      nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(x.size()));
      opt.set_lower_bounds(p.lower_bounds());
      opt.set_upper_bounds(p.upper_bounds());
      opt.set_min_objective(objective, &ctx);
      const int rows = p.constraint_count() - (o.barrier ? p.layout.steps : 0);
      opt.add_inequality_mconstraint(constraints, &ctx, std::vector<double>(rows, 1e-9));
      if (o.hard_terminal)
        opt.add_equality_mconstraint(terminal_constraints, &ctx, std::vector<double>(p.terminal_index.size() + 3, 1e-8));
      opt.set_ftol_rel(o.tolerance);
      opt.set_xtol_rel(1e-12);
      opt.set_maxeval(std::max(1, limit - ctx.evaluations));
      opt.set_maxtime(time_left(o, elapsed));
      double cost = 0;
      stop_message.clear();
      ctx.stationary.reset();
      try {
        nr = opt.optimize(x, cost);
      } catch (const nlopt::forced_stop&) {
        nr = nlopt::FORCED_STOP;
      } catch (const nlopt::roundoff_limited&) {
        nr = nlopt::ROUNDOFF_LIMITED;
        stop_message = "optimiser stopped on round-off";
      } catch (const std::runtime_error& e) {  // includes the callbacks' own, rethrown by NLopt
        nr = nlopt::FAILURE;
        const std::string what = e.what();
        stop_message = what == "nlopt failure" ? "SLSQP found no descent step" : what;
      }
      if (ctx.stationary) x = *ctx.stationary;  // first-order optimality ended the run
      if (nr == nlopt::MAXTIME_REACHED || nr == nlopt::MAXEVAL_REACHED || ctx.evaluations >= limit) break;
      // Every stop, a stationary one included, is confirmed by a fresh run
      // from the answer: a stationary point that is not a minimum (or a
      // measure fooled by a kink) does not survive it.
      const double f = objective_and_optimality(p, x).first;
      // Settled after two fresh runs in a row that each gained less than
      // kSettled: one such run is sometimes followed by a large gain.
      quiet = run > 0 && !(f < previous - kSettled * std::abs(previous)) ? quiet + 1 : 0;
      if (quiet >= 2) {
        settled = true;
        break;
      }
      previous = f;
    }
    summarise(p, x, r);
    r.optimality = objective_and_optimality(p, x).second;
    r.iterations = ctx.gradient_evaluations;
    r.evaluations = ctx.evaluations;
    const bool reached = r.final_error <= o.target_tolerance;
    // Converged: first-order optimality met, or a fresh SLSQP run from the
    // answer gained less than 1e-6 of the objective (the measure stays
    // above its tolerance at the kinks of the thrust limit and the clipping).
    const bool stationary = r.optimality <= o.optimality_tolerance || settled;
    const bool equilibrium =
        r.final_accel <= o.equilibrium_accel && r.final_pitch_accel <= o.equilibrium_pitch_accel;
    // Status by precedence: time limit, a violated path bound, then not
    // converged (target missed, not in equilibrium, not stationary). The
    // message lists every reason.
    std::vector<std::string> why;
    if (nr == nlopt::MAXTIME_REACHED) why.push_back("wall-time limit of " + std::to_string(o.time_limit_s) + " s reached");
    if (!r.feasible) why.push_back("a pitch path bound or the thrust limit is violated at the answer");
    if (!reached) {
      std::ostringstream t;
      t << "target not reached: final error " << r.final_error << " above " << o.target_tolerance;
      why.push_back(t.str());
    }
    if (!equilibrium) {
      std::ostringstream t;
      t << "not in equilibrium at t_f: acceleration " << r.final_accel << " m/s^2 (limit " << o.equilibrium_accel
        << "), pitch acceleration " << model::rad_to_deg(r.final_pitch_accel) << " deg/s^2 (limit "
        << model::rad_to_deg(o.equilibrium_pitch_accel) << ")";
      why.push_back(t.str());
    }
    if (!stationary && nr != nlopt::MAXTIME_REACHED) {
      std::ostringstream t;
      t << "first-order optimality " << r.optimality << " above " << o.optimality_tolerance
        << " and still improving on restart";
      if (r.evaluations >= o.max_iterations)
        t << " (iteration limit of " << o.max_iterations << " reached)";
      else if (nr == nlopt::MAXEVAL_REACHED || r.evaluations >= limit)
        t << " (SLSQP continuation stopped after " << kContinuation << " evaluations)";
      else if (!stop_message.empty())
        t << " (" << stop_message << ")";
      why.push_back(t.str());
    }
    if (nr == nlopt::MAXTIME_REACHED) r.status = TransitionStatus::kTimeLimit;
    else if (!r.feasible) r.status = TransitionStatus::kInfeasible;
    else if (!reached || !equilibrium || !stationary) r.status = TransitionStatus::kNotConverged;
    else r.status = TransitionStatus::kConverged;
    std::ostringstream m;
    for (std::size_t i = 0; i < why.size(); ++i) m << (i ? "; " : "") << why[i];
    r.message = m.str();
  } catch (const std::exception& e) {
    r = error_result(e);
  }
  return r;
}

/// optimise: run_sqp, then finish, against `guards`; an error result where
/// either throws.
template <class Elapsed>
TransitionResult optimise(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup,
                          const Commands& guess, const Elapsed& elapsed, const Guards& guards) {
  try {
    const Problem p(v, o, setup);
    return finish(p, run_sqp(p, guess, elapsed, guards, true), elapsed, guards.bar, true);
  } catch (const std::exception& e) {
    return error_result(e);
  }
}

/// Uniform draw in [0, 1) number k of start `start` (splitmix64 of the seed).
double draw(std::uint64_t seed, int start, int k) {
  return static_cast<double>(internal::point_seed(seed, static_cast<std::uint64_t>(start), k) >> 11) * 0x1.0p-53;
}

/// The pitch-pulse guess: an elevon pulse that pitches towards the target
/// (first quarter of the intervals) and back (second quarter), with full
/// thrust over the first half when pitching forward.
Commands pitch_pulse_guess(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& s) {
  const double full = 2 * std::min(v.T_cap, v.T_static);
  // Sign of the elevon that raises q_dot, from the model at the start.
  const double dq = model::state_rates(v, o.initial, s.thrust0, 0.1)[model::kQ] -
                    model::state_rates(v, o.initial, s.thrust0, -0.1)[model::kQ];
  const double towards = s.target[model::kTheta] < o.initial[model::kTheta] ? -1.0 : 1.0;
  const double de = 0.5 * model::deg_to_rad(25.0) * towards * (dq >= 0 ? 1.0 : -1.0);
  Commands c = s.guess;
  const int n = o.intervals;
  for (int k = 0; k < n; ++k) {
    c.elevon[k] = 4 * k < n ? de : (2 * k < n ? -de : 0.0);
    c.thrust[k] = towards < 0 && 2 * k < n ? full : std::min(s.thrust0, full);
  }
  return c;
}

/// A seeded random guess: elevon and thrust interpolated between four
/// uniform knots (elevon within half its range, thrust 20-100 % of the
/// largest), t_f uniform in [1, 6] s.
Commands random_guess(const model::Vehicle& v, const TransitionOptions& o, int start) {
  constexpr int kKnots = 4;
  const double full = 2 * std::min(v.T_cap, v.T_static);
  std::array<double, kKnots> de{}, T{};
  for (int j = 0; j < kKnots; ++j) {
    de[j] = (draw(o.seed, start, 2 * j) - 0.5) * model::deg_to_rad(25.0);
    T[j] = (0.2 + 0.8 * draw(o.seed, start, 2 * j + 1)) * full;
  }
  Commands c;
  const int n = o.intervals;
  for (int k = 0; k < n; ++k) {
    const double pos = (k + 0.5) / n * (kKnots - 1);
    const int j = std::min(kKnots - 2, static_cast<int>(pos));
    const double f = pos - j;
    c.elevon.push_back((1 - f) * de[j] + f * de[j + 1]);
    c.thrust.push_back((1 - f) * T[j] + f * T[j + 1]);
  }
  c.final_time = std::clamp(1.0 + 5.0 * draw(o.seed, start, 2 * kKnots), o.min_final_time, o.max_final_time);
  return c;
}

/// Order of results: a better status first (converged, not converged,
/// infeasible, time limit, error), then the lower objective.
bool better(const TransitionResult& a, const TransitionResult& b) {
  const auto rank = [](TransitionStatus s) {
    switch (s) {
      case TransitionStatus::kConverged: return 0;
      case TransitionStatus::kNotConverged: return 1;
      case TransitionStatus::kInfeasible: return 2;
      case TransitionStatus::kTimeLimit: return 3;
      default: return 4;
    }
  };
  if (rank(a.status) != rank(b.status)) return rank(a.status) < rank(b.status);
  return a.objective_value < b.objective_value;
}

/// Terminal-weight escalations of an answer that misses its target, and their factor.
constexpr int kEscalations = 2;
constexpr double kEscalation = 10.0;

/// Not converged with a near miss of the target (final error above the
/// tolerance, below kEscalation times it) on a feasible path: the penalty
/// traded the miss for time. A far miss is a target beyond reach.
bool near_miss(const TransitionResult& r, const TransitionOptions& o) {
  return r.status == TransitionStatus::kNotConverged && r.feasible && r.final_error > o.target_tolerance &&
         r.final_error < kEscalation * o.target_tolerance;
}

/// The multi-start search's bookkeeping: the best result so far and the
/// work of every solve.
struct Search {
  TransitionResult best;
  bool have = false;
  bool stopped = false;  ///< a solve was cut short (time limit): no further start
  int iterations = 0, evaluations = 0, tried = 0;
  std::vector<std::vector<double>> coarse_answers;  ///< of the starts solved so far, in order (decision vectors)
  std::vector<std::vector<double>> answers;  ///< converged fine answers so far (decision vectors, with the incumbent's)
  /// Fine solves whose SQP stopped short of optimality, in the order of
  /// their starts: continued by SLSQP once every start has had its SQP
  /// (continue_open()).
  std::vector<std::pair<StartKind, SqpStop>> open;
  /// The best converged objective so far, the bar of the next solve (a
  /// seeded re-solve starts with the case's own answer).
  double bar() const {
    const double own = have && best.status == TransitionStatus::kConverged ? best.objective_value
                                                                            : std::numeric_limits<double>::infinity();
    return std::min(own, incumbent);
  }
  double incumbent = std::numeric_limits<double>::infinity();  ///< an answer found before the search
  /// The bar of a start's SQP: bar(), lowered to the objective of every
  /// open solve (a start that cannot beat where an earlier one's SQP
  /// stopped is pruned; SLSQP only lowers that objective further).
  double sqp_bar() const {
    double b = bar();
    for (const auto& w : open) b = std::min(b, w.second.at_x.cost);
    return b;
  }
};

/// Counts the work of `t`, a fine solve from start `kind`, and keeps it in
/// `s` if it is better (a solve cut short by the time limit ends the search).
void keep(StartKind kind, TransitionResult t, Search& s) {
  s.iterations += t.iterations;
  s.evaluations += t.evaluations;
  if (t.status == TransitionStatus::kTimeLimit) {  // cut short: never another answer
    s.best = std::move(t);
    s.best.best_start = kind;
    s.stopped = true;
    return;
  }
  if (!s.have || better(t, s.best)) {
    s.best = std::move(t);
    s.best.best_start = kind;
    s.have = true;
  }
}

/// keep() for a solve of `p`, whose converged answer joins `s.answers`.
void record(StartKind kind, TransitionResult t, const Problem& p, Search& s) {
  if (t.status == TransitionStatus::kConverged) s.answers.push_back(p.pack(t.commands));
  keep(kind, std::move(t), s);
}

/// The coarse first solve's optimality tolerance, in units of the fine
/// solve's: its answer only seeds the fine solve. At 100 (against 1)
/// static-vs-dynamic takes 1.6 % fewer gradient evaluations over 8 seeds
/// and the paper cases solved alone 4.6 % fewer, with the same answers; at
/// 1000 one paper case ends 0.5 % higher (docs/solvers.md).
constexpr double kCoarseTolerance = 100;

/// Solves from start `kind` with `guess` (a coarse first solve first where
/// `coarse` applies) and keeps the answer in `s` if it is better. A coarse
/// solve that comes within kSameBasin of an earlier start's coarse answer
/// ends there, and the start's fine solve is skipped: it would end at the
/// earlier start's minimum; a fine solve that comes so close to a
/// converged answer in `s.answers` is abandoned for the same reason. A
/// fine solve whose SQP stops short of optimality below the bar waits in
/// `s.open` for its SLSQP continuation (continue_open()), and the SQPs of
/// later starts are pruned against it too (Search::sqp_bar()).
template <class Elapsed>
void try_start(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup, StartKind kind,
               const Commands& guess, int coarse, const Elapsed& elapsed, Search& s) {
  ++s.tried;
  Commands g = guess;
  if (coarse > 0 && coarse < o.intervals) {
    TransitionOptions oc = o;
    oc.intervals = coarse;
    oc.substeps = std::max(1, static_cast<int>(std::lround(double(o.intervals) * o.substeps / oc.intervals)));
    oc.time_limit_s = 0.5 * o.time_limit_s;
    oc.optimality_tolerance = kCoarseTolerance * o.optimality_tolerance;
    TransitionResult c;
    std::optional<std::vector<double>> xc;  // the coarse answer, unless it joined an earlier one
    try {
      const Problem pc(v, oc, setup);
      SqpStop st = run_sqp(pc, resample(guess, coarse), elapsed,
                           Guards{std::numeric_limits<double>::infinity(), s.coarse_answers}, false);
      const bool joined = st.joined;
      c = finish(pc, std::move(st), elapsed, std::numeric_limits<double>::infinity(), false);
      if (!joined && c.status != TransitionStatus::kError) xc = pc.pack(c.commands);
    } catch (const std::exception& e) {
      c = error_result(e);
    }
    s.iterations += c.iterations;
    s.evaluations += c.evaluations;
    if (c.status == TransitionStatus::kTimeLimit) {
      // A guess cut short depends on the machine's speed: refuse to build
      // on it, so that a converged answer never depends on the time limit.
      s.best = c;
      s.best.message = "coarse first solve: " + c.message;
      s.stopped = true;
      return;
    }
    if (c.status != TransitionStatus::kError) {
      if (!xc) return;
      for (const std::vector<double>& a : s.coarse_answers)
        if (internal::basin_distance(a, *xc) < internal::kSameBasin) return;
      s.coarse_answers.push_back(std::move(*xc));
      g = resample(c.commands, o.intervals);
    }
  }
  try {
    const Problem p(v, o, setup);
    SqpStop st = run_sqp(p, g, elapsed, Guards{s.sqp_bar(), s.answers}, true);
    if (st.open() && !(st.at_x.cost > s.bar() * (1 - internal::kMustGain))) {
      s.open.emplace_back(kind, std::move(st));
      return;
    }
    record(kind, finish(p, std::move(st), elapsed, s.bar(), true), p, s);
  } catch (const std::exception& e) {
    keep(kind, error_result(e), s);
  }
}

/// The SLSQP continuations of `s.open`, lowest SQP objective first, each
/// against the bar of the answers so far (so that a start the others have
/// beaten is abandoned, not continued); the order of starts breaks ties.
template <class Elapsed>
void continue_open(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup,
                   const Elapsed& elapsed, Search& s) {
  if (s.open.empty()) return;
  std::stable_sort(s.open.begin(), s.open.end(),
                   [](const auto& a, const auto& b) { return a.second.at_x.cost < b.second.at_x.cost; });
  const Problem p(v, o, setup);
  for (auto& [kind, st] : s.open) {
    if (s.stopped) break;
    record(kind, finish(p, std::move(st), elapsed, s.bar(), true), p, s);
  }
  s.open.clear();
}

/// Whether another start may begin after `tried` starts of `total`; if not,
/// `s` says time_limit: fewer starts would depend on the machine's speed.
template <class Elapsed>
bool may_start(const TransitionOptions& o, const Elapsed& elapsed, std::size_t total, Search& s) {
  if (s.stopped) return false;
  if (s.tried == 0 || elapsed() < o.time_limit_s) return true;
  s.best.status = TransitionStatus::kTimeLimit;
  s.best.message = "wall-time limit of " + std::to_string(o.time_limit_s) + " s reached after " + std::to_string(s.tried) +
                   " of " + std::to_string(total) + " starts";
  s.stopped = true;
  return false;
}

/// A penalty answer can trade a terminal miss for flight time: a near
/// miss is solved again from its own commands with the terminal weights
/// raised tenfold, at most kEscalations times, and the answer of the
/// raised weights is kept once its final error is smaller, with its
/// objective value under the objective's own weights (so that it compares
/// with other starts and seeds; its optimality stays that of the solve).
template <class Elapsed>
void escalate(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup,
              const Elapsed& elapsed, Search& s) {
  TransitionOptions raised = o;
  for (int k = 0; k < kEscalations && s.have && !s.stopped && near_miss(s.best, o); ++k) {
    ObjectiveWeights w = raised.weights.value_or(default_weights(o.objective));
    for (double& t : w.terminal) t *= kEscalation;
    raised.weights = w;
    TransitionResult t = optimise(v, raised, setup, s.best.commands, elapsed, Guards{});
    s.iterations += t.iterations;
    s.evaluations += t.evaluations;
    if (t.status == TransitionStatus::kTimeLimit || t.status == TransitionStatus::kError) break;
    if (t.final_error < s.best.final_error) {
      const StartKind kind = s.best.best_start;
      s.best = std::move(t);
      s.best.best_start = kind;
      const Problem own(v, o, setup);
      Evaluation e;
      internal::evaluate(own, own.pack(s.best.commands), false, e);
      s.best.objective_value = e.cost;
    }
  }
}

/// Fresh solves of a converged answer that is not stationary (it settled
/// under SLSQP restarts, or at a kink of the clipped commands), at most this
/// many: each starts the SQP anew from the answer (its l1 penalty and
/// damping reset), and the polishing stops once one gains less than
/// internal::kMustGain of the objective.
constexpr int kPolishes = 2;

template <class Elapsed>
void polish(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup, const Elapsed& elapsed,
            Search& s) {
  for (int k = 0; k < kPolishes && s.have && !s.stopped; ++k) {
    if (s.best.status != TransitionStatus::kConverged || s.best.optimality <= o.optimality_tolerance) break;
    TransitionResult t = optimise(v, o, setup, s.best.commands, elapsed, Guards{});
    s.iterations += t.iterations;
    s.evaluations += t.evaluations;
    if (t.status == TransitionStatus::kTimeLimit || t.status == TransitionStatus::kError) break;
    const double before = s.best.objective_value;
    if (!better(t, s.best)) break;
    const StartKind kind = s.best.best_start;
    s.best = std::move(t);
    s.best.best_start = kind;
    if (s.best.objective_value > before * (1 - internal::kMustGain)) break;
  }
}

}  // namespace

std::optional<TransitionSetup> checked_setup(const model::Vehicle& v, const TransitionOptions& o, std::string& error) {
  error = o.validate();
  if (!error.empty()) return std::nullopt;
  try {
    return transition_setup(v, o);
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
}

TransitionResult solve_transition(const model::Vehicle& v, const TransitionOptions& o, const Commands* warm_start) {
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  const std::optional<TransitionSetup> setup = checked_setup(v, o, error);
  if (!setup) {
    TransitionResult r;
    r.status = TransitionStatus::kError;
    r.message = error;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
  TransitionResult r = solve_transition(v, o, *setup, warm_start);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

TransitionResult solve_transition(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup,
                                  const Commands* warm_start) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  TransitionResult r;
  if (std::string e = o.validate(); !e.empty()) {
    r.status = TransitionStatus::kError;
    r.message = std::move(e);
    return r;
  }
  // The starts, in order: the warm start, then the default guess, the
  // pitch pulse and seeded random guesses up to `starts`.
  std::vector<std::pair<StartKind, Commands>> starts;
  if (warm_start) starts.emplace_back(StartKind::kWarm, *warm_start);
  for (int k = 0; k < o.starts; ++k) {
    if (k == 0) starts.emplace_back(StartKind::kDefault, setup.guess);
    else if (k == 1) starts.emplace_back(StartKind::kPitchPulse, pitch_pulse_guess(v, o, setup));
    else starts.emplace_back(StartKind::kRandom, random_guess(v, o, k));
  }
  // Coarse first solve of every guess but a warm start: the same step size
  // on fewer intervals.
  const int coarse = o.coarse_intervals.value_or(objective_info(o.objective).coarse_intervals);
  Search s;
  for (const auto& [kind, guess] : starts) {
    if (!may_start(o, elapsed, starts.size(), s)) break;
    try_start(v, o, setup, kind, guess, kind == StartKind::kWarm ? 0 : coarse, elapsed, s);
  }
  continue_open(v, o, setup, elapsed, s);
  escalate(v, o, setup, elapsed, s);
  polish(v, o, setup, elapsed, s);
  r = std::move(s.best);
  r.starts_tried = s.tried;
  r.iterations = s.iterations;
  r.evaluations = s.evaluations;
  r.wall_s = elapsed();
  return r;
}

TransitionResult improve_transition(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup,
                                    TransitionResult previous, std::span<const WarmStart> warm) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  // An answer cut short or failed is kept as it is: no solve builds on it.
  if (warm.empty() || previous.status == TransitionStatus::kTimeLimit || previous.status == TransitionStatus::kError ||
      !o.validate().empty())
    return previous;
  TransitionResult r;
  Search s;
  if (previous.status == TransitionStatus::kConverged) {
    s.incumbent = previous.objective_value;
    s.answers.push_back(internal::Problem(v, o, setup).pack(previous.commands));
  }
  for (const WarmStart& w : warm) {
    if (!may_start(o, elapsed, warm.size(), s)) break;
    const bool same = static_cast<int>(w.commands.elevon.size()) == o.intervals &&
                      static_cast<int>(w.commands.thrust.size()) == o.intervals;
    try_start(v, o, setup, w.kind, same ? w.commands : resample(w.commands, o.intervals), 0, elapsed, s);
  }
  continue_open(v, o, setup, elapsed, s);
  escalate(v, o, setup, elapsed, s);
  // Polishing a re-solve that does not beat the case's answer is wasted.
  if (s.have && better(s.best, previous)) polish(v, o, setup, elapsed, s);
  const int tried = previous.starts_tried + s.tried;
  const int iterations = previous.iterations + s.iterations, evaluations = previous.evaluations + s.evaluations;
  const double wall = previous.wall_s + elapsed();
  if (s.stopped) {
    // Cut short by the limit: the case's result would depend on the machine's speed.
    r = std::move(s.best);
    r.message = "seeded re-solves: " + r.message;
  } else if (s.have && better(s.best, previous)) {
    r = std::move(s.best);
  } else {
    r = std::move(previous);
  }
  r.starts_tried = tried;
  r.iterations = iterations;
  r.evaluations = evaluations;
  r.wall_s = wall;
  return r;
}

}  // namespace tailsweep::engine
