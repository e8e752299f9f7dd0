// Transition optimisation (docs/model.md section 6): piecewise-constant
// elevon and thrust commands over n equal intervals plus the free final
// time, integrated with fixed-step RK4, exact gradients by forward
// sensitivities through the integrator, solved by a Gauss-Newton SQP (or
// NLopt's SLSQP, also its fallback).
// Angles in rad, state X = [u, w, q, x, z, theta] in the body/inertial
// frames of docs/model.md section 1.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tailsweep/engine/objectives.hpp"
#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/actuators.hpp"
#include "tailsweep/model/dynamics.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::engine {

/// Outcome of one optimisation (values are the HDF5 `status` flags).
enum class TransitionStatus : std::int8_t {
  kNotRun = 0,
  kConverged = 1,     ///< optimiser converged, every constraint held, target reached
  kNotConverged = 2,  ///< optimiser stopped (iterations) or missed its target
  kInfeasible = 3,    ///< a bound or path constraint is violated at the answer
  kTimeLimit = 4,     ///< stopped by the wall-time limit
  kError = 5,         ///< exception or NaN
};

}  // namespace tailsweep::engine

template <>
struct tailsweep::EnumNames<tailsweep::engine::TransitionStatus> {
  static constexpr std::array<std::string_view, 6> names{"not_run",    "converged", "not_converged",
                                                         "infeasible", "time_limit", "error"};
};

namespace tailsweep::engine {

/// The optimiser of the discretised problem (docs/model.md section 6).
enum class TransitionSolver : std::int8_t {
  kSlsqp = 0,        ///< NLopt SLSQP, restarted until first-order optimality holds
  kGaussNewton = 1,  ///< Gauss-Newton SQP, SLSQP from its answer where it stops short of optimality
};

}  // namespace tailsweep::engine

template <>
struct tailsweep::EnumNames<tailsweep::engine::TransitionSolver> {
  static constexpr std::array<std::string_view, 2> names{"slsqp", "gauss_newton"};
};

namespace tailsweep::engine {

/// Options of one transition job. Angles in rad, speeds m/s, times s.
struct TransitionOptions {
  Objective objective = Objective::kForwardJ1;
  model::ActuatorMode actuator = model::ActuatorMode::kLag;
  model::State<double> initial{};    ///< X(0); x, z usually 0
  int intervals = 20;                ///< n, piecewise-constant command intervals
  /// Without a warm start, first solve with this many intervals (same step
  /// size) and start the n-interval problem from that answer; 0: off; none:
  /// the objective's default (5 for forward, flight and hover objectives,
  /// where it is faster and finds better minima; off for backward ones,
  /// where it finds worse ones).
  std::optional<int> coarse_intervals;
  int substeps = 5;                  ///< N_t RK4 steps per interval
  double final_airspeed = 12.0;      ///< forward J1/J2, forward flight target, m/s
  double climb_speed = -8.0;         ///< hover climb target w_f (< 0 climbs), m/s
  double altitude_gain = 10.0;       ///< forward J3 target h(t_f) - h(0), m
  double pitch_min = -1.7453292519943295;  ///< path bound on theta, rad (-100 deg)
  double pitch_max = 0.17453292519943295;  ///< path bound on theta, rad (10 deg)
  double hover_pitch_limit = 0.17453292519943295;  ///< hover climb |theta| bound, rad
  std::optional<ObjectiveWeights> weights;  ///< none: the objective's default weights
  double min_final_time = 0.2;       ///< s
  double max_final_time = 20.0;      ///< s
  int max_iterations = 3000;         ///< optimiser evaluations per start, over its SLSQP runs
  /// Pitch path bounds as SLSQP inequality constraints, or (the paper's
  /// way) as a log barrier mu sum -log(-g) in the cost, extended
  /// quadratically near the bound so that every iterate can be evaluated.
  bool barrier = false;
  double barrier_weight = 1e-3;      ///< mu, same units as the cost
  bool hard_terminal = false;        ///< also impose the weighted final-state components and
                                     ///< the accelerations at t_f as equality constraints
  TransitionSolver solver = TransitionSolver::kGaussNewton;  ///< the optimiser (SLSQP alone with barrier or hard_terminal)
  double time_limit_s = 120.0;       ///< wall-time limit of the job, s (results depend on load once it binds)
  double tolerance = 1e-6;           ///< relative objective change that ends one SLSQP run (then optimality is checked)
  double target_tolerance = 0.05;    ///< final-error norm counted as reaching the target
  /// Options of the trims behind the target and start states (the spec's
  /// `trim`); its elevon_limit_rad also bounds the elevon commands.
  TrimOptions trim;
  /// Equilibrium on arrival: |(u_dot, w_dot)| at t_f (m/s^2) and |q_dot|
  /// (rad/s^2) with the realised actuators, above which a case is not converged.
  double equilibrium_accel = 0.5;
  double equilibrium_pitch_accel = 0.1;
  /// First-order optimality: the projected gradient of the Lagrangian,
  /// infinity norm in the scaled variables, relative to max(1, |J|).
  double optimality_tolerance = 1e-4;
  /// Starts of the multi-start search (>= 1): the default guess, a pitch
  /// pulse, then seeded random guesses; the warm start, when given, first.
  int starts = 3;
  std::uint64_t seed = 1;            ///< random starts: splitmix64 of (seed, start index); the spec seed

  /// Empty if valid, else a message naming the first violated option.
  std::string validate() const;
};

/// Piecewise-constant commands: elevon (rad) and total thrust (N).
struct Commands {
  std::vector<double> elevon;
  std::vector<double> thrust;
  double final_time = 0;  ///< s
};

/// The trajectory at every sub-step (and t = 0).
struct Trajectory {
  std::vector<double> time;            ///< s
  std::vector<model::State<double>> state;
  std::vector<double> thrust_cmd, elevon_cmd;  ///< N, rad
  std::vector<double> thrust, elevon;          ///< realised (acting thrust), N, rad
  std::vector<double> thrust_limit;            ///< N
  std::vector<double> alpha_in, alpha_out, airspeed;  ///< rad, rad, m/s
};

/// Which start gave the answer (values are the HDF5 `best_start` flags).
enum class StartKind : std::int8_t {
  kDefault = 0,     ///< the objective's default guess (after the coarse first solve)
  kPitchPulse = 1,  ///< full thrust with a pitch pulse towards the target pitch
  kRandom = 2,      ///< a seeded random guess
  kWarm = 3,        ///< a warm start given to solve_transition
  kSibling = 4,     ///< the answer of another objective of the same design, initial state and actuator
  kNeighbour = 5,   ///< the answer of the neighbouring initial state of the sweep (same objective)
};

}  // namespace tailsweep::engine

template <>
struct tailsweep::EnumNames<tailsweep::engine::StartKind> {
  static constexpr std::array<std::string_view, 6> names{"default", "pitch_pulse", "random",
                                                         "warm",    "sibling",     "neighbour"};
};

namespace tailsweep::engine {

/// Result of one optimisation.
struct TransitionResult {
  TransitionStatus status = TransitionStatus::kNotRun;
  std::string message;                 ///< why, when not converged
  Commands commands;
  Trajectory trajectory;
  model::State<double> target{};       ///< X_f (x, z entries unused unless weighted)
  double final_time = 0;               ///< s
  double final_error = 0;              ///< |W-weighted state error|: sqrt of sum over weighted entries, SI
  double dh_final = 0;                 ///< h(t_f) - h(0), m
  double dh_max_loss = 0;              ///< max over t of h(0) - h(t), >= 0, m
  double alpha_in_max = 0, alpha_out_max = 0;  ///< max |alpha|, rad
  double q_max = 0;                    ///< max |q|, rad/s
  bool feasible = false;               ///< every bound and path constraint held
  bool tail_first = false;             ///< some sample has u_a = -w < 0 (vortex ring:
                                       ///< momentum theory, eq. 2.2, does not hold there)
  double final_accel = 0;              ///< |(u_dot, w_dot)| at t_f, realised actuators, m/s^2
  double final_pitch_accel = 0;        ///< |q_dot| at t_f, realised actuators, rad/s^2
  double optimality = 0;               ///< first-order optimality measure at the answer (see options)
  int starts_tried = 0;                ///< starts of the multi-start search
  StartKind best_start = StartKind::kDefault;
  double objective_value = 0;
  int iterations = 0;                  ///< optimiser iterations (gradient evaluations)
  int evaluations = 0;                 ///< simulations
  double wall_s = 0;
};

/// The objective's target state X_f and the realised actuators at t = 0
/// (thrust N, elevon rad). Forward targets come from the trim engine (level
/// flight, flight-path angle 0). Throws std::runtime_error if a target trim
/// does not exist for this vehicle.
struct TransitionSetup {
  model::State<double> target{};
  double thrust0 = 0, elevon0 = 0;
  Commands guess;  ///< the objective's default initial guess
  /// A trim the set-up came from: airspeed (m/s), pitch (rad) and root.
  struct Trim {
    double airspeed = 0, pitch = 0;
    TrimVariables root;
  };
  /// The start actuators' trim (none: thrust0 = m g, elevon0 = 0) and the
  /// target's level-flight trim (none for a hover or climb target), for the
  /// set-up's parameter derivatives (transition_sensitivity).
  std::optional<Trim> start_trim, level_trim;
};
TransitionSetup transition_setup(const model::Vehicle& v, const TransitionOptions& o);

/// transition_setup(v, o) for valid options, or std::nullopt with `error`
/// saying why (an invalid option, or no target trim): what solve_transition
/// reports as an error result.
std::optional<TransitionSetup> checked_setup(const model::Vehicle& v, const TransitionOptions& o, std::string& error);

/// Solves one transition from the multi-start guesses (options.starts);
/// `warm_start` (same interval count) is tried first, without a coarse
/// first solve. Never throws for an expected failure: the status says.
TransitionResult solve_transition(const model::Vehicle& v, const TransitionOptions& o,
                                  const Commands* warm_start = nullptr);
/// The same with the case's set-up given (checked_setup(v, o)): a caller
/// that solves one case several times (seeded re-solves) computes its
/// trims once.
TransitionResult solve_transition(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup,
                                  const Commands* warm_start = nullptr);

/// A warm start of a seeded re-solve: another case's answer and its kind
/// (kSibling, kNeighbour or kWarm).
struct WarmStart {
  StartKind kind = StartKind::kWarm;
  Commands commands;  ///< resampled onto o.intervals (by interval midpoint) if its count differs
};

/// Solves the case of `previous` (solve_transition's result for the same
/// vehicle and options) again from each of `warm`, in order, without a
/// coarse first solve, and keeps the best of all (converged before not
/// converged, then the lower objective; ties keep `previous`). The
/// re-solves have their own wall-time limit of o.time_limit_s; reaching it
/// makes the case time_limit. starts_tried, iterations, evaluations and
/// wall_s add up over both calls. A `previous` that is time_limit or error
/// is returned as it is.
TransitionResult improve_transition(const model::Vehicle& v, const TransitionOptions& o, TransitionResult previous,
                                    std::span<const WarmStart> warm);
/// The same with the case's set-up given (checked_setup(v, o)).
TransitionResult improve_transition(const model::Vehicle& v, const TransitionOptions& o, const TransitionSetup& setup,
                                    TransitionResult previous, std::span<const WarmStart> warm);

}  // namespace tailsweep::engine
