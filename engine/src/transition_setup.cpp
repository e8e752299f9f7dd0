// Objectives: names, default weights, target states, start actuators and
// default initial guesses.
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "tailsweep/engine/transition.hpp"
#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::kQ;
using model::kTheta;
using model::kU;
using model::kW;
using model::kZ;

/// Level-flight trim (flight-path angle 0) at airspeed V: the pitch whose
/// trim has alpha_out = theta + 90 deg, found by secant iteration on the
/// flight-path angle of the trim engine's result.
TrimPoint level_flight_trim(const model::Vehicle& v, double V) {
  const TrimOptions o;
  const auto gamma = [&](double theta, TrimPoint& p) {
    p = trim_point(v, V, theta, o);
    return p.status == TrimStatus::kTrimmed ? p.flight_path : std::numeric_limits<double>::quiet_NaN();
  };
  TrimPoint p0, p1;
  double t0 = model::deg_to_rad(-85), t1 = model::deg_to_rad(-80);
  double g0 = gamma(t0, p0), g1 = gamma(t1, p1);
  for (int it = 0; it < 40 && std::isfinite(g0) && std::isfinite(g1); ++it) {
    if (std::abs(g1) < 1e-10) return p1;
    const double t2 = t1 - g1 * (t1 - t0) / (g1 - g0);
    t0 = t1;
    g0 = g1;
    p0 = p1;
    t1 = t2;
    g1 = gamma(t1, p1);
  }
  std::ostringstream m;
  m << "no level-flight trim (flight-path angle 0) at " << V << " m/s for this vehicle";
  throw std::runtime_error(m.str());
}

model::State<double> trim_state(double V, const TrimPoint& p, double pitch) {
  model::State<double> s{};
  s[kU] = V * std::sin(p.alpha_out);
  s[kW] = -V * std::cos(p.alpha_out);
  s[kQ] = 0;
  s[kTheta] = pitch;
  return s;
}

}  // namespace

std::string_view to_string(Objective o) { return kObjectiveNames[static_cast<std::size_t>(o)]; }

std::optional<Objective> parse_objective(std::string_view name) {
  for (std::size_t i = 0; i < kObjectiveNames.size(); ++i)
    if (kObjectiveNames[i] == name) return static_cast<Objective>(i);
  return std::nullopt;
}

const char* to_string(TransitionStatus s) {
  switch (s) {
    case TransitionStatus::kNotRun: return "not_run";
    case TransitionStatus::kConverged: return "converged";
    case TransitionStatus::kNotConverged: return "not_converged";
    case TransitionStatus::kInfeasible: return "infeasible";
    case TransitionStatus::kTimeLimit: return "time_limit";
    case TransitionStatus::kError: return "error";
  }
  return "unknown";
}

ObjectiveWeights default_weights(Objective o) {
  ObjectiveWeights w;
  // Speeds (m/s)^-2, pitch rate (rad/s)^-2, pitch rad^-2: a 0.05 m/s or
  // 0.3 deg miss costs about as much as 2.5 ms of flight time.
  const std::array<double, 6> reach{100, 100, 10, 0, 0, 1000};
  w.terminal = reach;
  w.time = 1.0;
  w.smoothness = 1e-3;
  switch (o) {
    case Objective::kForwardJ1:
    case Objective::kForwardFlight:
    case Objective::kHoverClimb:
      break;
    case Objective::kForwardJ2:
      w.altitude = 1.0;
      break;
    case Objective::kForwardJ3:
      w.terminal = {0, 0, 10, 0, 10, 1000};  // altitude and level pitch, not speed
      break;
    case Objective::kBackwardJ1:
    case Objective::kBackwardJ2:
      // Hover must be met closely even against the effort and altitude terms.
      w.terminal = {1000, 1000, 100, 0, 0, 10000};
      w.time = 0.1;
      w.smoothness = 0.1;
      w.effort = 1.0;
      w.altitude = o == Objective::kBackwardJ2 ? 0.01 : 0.0;  // the climb is tens of metres
      break;
    case Objective::kBackwardJ3:
      w.terminal = {1000, 1000, 100, 0, 0, 10000};
      w.time = 10.0;
      break;
  }
  return w;
}

std::string TransitionOptions::validate() const {
  std::ostringstream e;
  const auto finite = [](double x) { return std::isfinite(x); };
  for (double x : initial)
    if (!finite(x)) return "transition.initial: every component must be finite";
  if (intervals < 1) e << "transition.intervals = " << intervals << ": must be >= 1";
  else if (coarse_intervals && *coarse_intervals < 0)
    e << "transition.coarse_intervals = " << *coarse_intervals << ": must be >= 0";
  else if (substeps < 1) e << "transition.substeps = " << substeps << ": must be >= 1";
  else if (!(pitch_min < pitch_max)) e << "transition.pitch bounds: min must be below max";
  else if (initial[model::kTheta] < pitch_min || initial[model::kTheta] > pitch_max)
    e << "transition.initial: theta0 = " << model::rad_to_deg(initial[model::kTheta])
      << " deg lies outside the path bounds [" << model::rad_to_deg(pitch_min) << ", "
      << model::rad_to_deg(pitch_max) << "] deg";
  else if (objective == Objective::kHoverClimb && std::abs(initial[model::kTheta]) > hover_pitch_limit)
    e << "transition.initial: theta0 = " << model::rad_to_deg(initial[model::kTheta])
      << " deg lies outside the hover-climb bound of +-" << model::rad_to_deg(hover_pitch_limit) << " deg";
  else if (!(final_airspeed > 0)) e << "transition.final_airspeed = " << final_airspeed << ": must be > 0 m/s";
  else if (!(min_final_time > 0 && min_final_time < max_final_time))
    e << "transition.final_time bounds: need 0 < min < max";
  else if (starts < 1) e << "transition.starts = " << starts << ": must be >= 1";
  else if (!(optimality_tolerance > 0)) e << "transition.optimality_tolerance = " << optimality_tolerance << ": must be > 0";
  else if (!(equilibrium_accel > 0 && equilibrium_pitch_accel > 0))
    e << "transition equilibrium limits: must be > 0";
  else if (max_iterations < 1) e << "transition.max_iterations = " << max_iterations << ": must be >= 1";
  else if (!(time_limit_s > 0)) e << "transition.time_limit = " << time_limit_s << ": must be > 0 s";
  else if (!(tolerance > 0)) e << "transition.tolerance = " << tolerance << ": must be > 0";
  else if (!(barrier_weight > 0)) e << "transition.barrier_weight = " << barrier_weight << ": must be > 0";
  else if (weights) {
    const ObjectiveWeights& w = *weights;
    for (double x : w.terminal)
      if (!(x >= 0) || !finite(x)) return "transition.weights.terminal: every weight must be >= 0";
    for (auto [name, x] : {std::pair{"time", w.time}, {"altitude", w.altitude}, {"smoothness", w.smoothness},
                           {"effort", w.effort}, {"accel", w.accel}, {"pitch_accel", w.pitch_accel}})
      if (!(x >= 0) || !finite(x)) {
        e << "transition.weights." << name << " = " << x << ": must be >= 0";
        break;
      }
  }
  return e.str();
}

TransitionSetup transition_setup(const model::Vehicle& v, const TransitionOptions& o) {
  TransitionSetup s;
  const model::State<double>& x0 = o.initial;
  // Start actuators: the static trim of the initial airspeed and pitch when
  // it trims, else the hover trim.
  const double V0 = std::hypot(x0[kU], x0[kW]);
  TrimPoint start = trim_point(v, V0, x0[kTheta], TrimOptions{});
  if (start.status != TrimStatus::kTrimmed) start = trim_point(v, 0.0, 0.0, TrimOptions{});
  s.thrust0 = start.status == TrimStatus::kTrimmed ? start.thrust : v.m * model::kGravity;
  s.elevon0 = start.status == TrimStatus::kTrimmed ? start.elevon : 0.0;

  switch (o.objective) {
    case Objective::kForwardJ1:
    case Objective::kForwardJ2:
    case Objective::kForwardFlight: {
      const TrimPoint level = level_flight_trim(v, o.final_airspeed);
      s.target = trim_state(o.final_airspeed, level, level.alpha_out - 0.5 * std::numbers::pi);
      break;
    }
    case Objective::kForwardJ3: {
      const TrimPoint level = level_flight_trim(v, o.final_airspeed);
      s.target = trim_state(o.final_airspeed, level, level.alpha_out - 0.5 * std::numbers::pi);
      s.target[kZ] = x0[kZ] - o.altitude_gain;
      break;
    }
    case Objective::kBackwardJ1:
    case Objective::kBackwardJ2:
    case Objective::kBackwardJ3:
      s.target = {};
      break;
    case Objective::kHoverClimb:
      s.target = {};
      s.target[kW] = o.climb_speed;
      break;
  }
  s.target[model::kX] = x0[model::kX];
  if (o.objective != Objective::kForwardJ3) s.target[kZ] = x0[kZ];

  const double guess_time = o.objective == Objective::kHoverClimb ? 3.0 : 2.5;
  s.guess.final_time = guess_time;
  s.guess.elevon.assign(o.intervals, 0.0);
  s.guess.thrust.assign(o.intervals, std::min(s.thrust0, 2 * std::min(v.T_cap, v.T_static)));
  return s;
}

}  // namespace tailsweep::engine
