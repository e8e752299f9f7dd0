// Transition set-up from the objective's row (objectives.hpp): option
// checks, target states, start actuators and default initial guesses.
#include <cmath>
#include <numbers>
#include <span>
#include <sstream>
#include <stdexcept>

#include "tailsweep/engine/transition.hpp"
#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "tailsweep/model/units.hpp"
#include "trim_curve.hpp"
#include "trim_deadline.hpp"
#include "trim_fast.hpp"

namespace tailsweep::engine {
namespace {

using model::kQ;
using model::kTheta;
using model::kU;
using model::kW;
using model::kZ;

/// Level-flight trim (flight-path angle 0) at airspeed V: the pitch whose
/// trim has alpha_out = theta + 90 deg, found by secant iteration on the
/// flight-path angle of the trim engine's result. With the `fast` method
/// the trim curve of V is traced once and every secant pitch is trimmed on
/// it (the same trims as trim_point, which traces it again per pitch).
TrimPoint level_flight_trim(const model::Vehicle& v, double V, const TrimOptions& o) {
  const bool fast = o.method == TrimMethod::kFast;
  const internal::TrimCurve curve = fast ? internal::trace_trim_curve(v, V, o) : internal::TrimCurve{};
  const auto gamma = [&](double theta, TrimPoint& p) {
    p = fast ? internal::trim_column_on_curve(v, V, curve, std::span<const double>(&theta, 1), o,
                                              internal::deadline_after(o.time_limit_s))
                   .front()
             : trim_point(v, V, theta, o);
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
  else if (objective_info(objective).hold_pitch && std::abs(initial[model::kTheta]) > hover_pitch_limit)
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
  double V0 = std::hypot(x0[kU], x0[kW]), theta0 = x0[kTheta];
  TrimPoint start = trim_point(v, V0, theta0, o.trim);
  if (start.status != TrimStatus::kTrimmed) start = trim_point(v, V0 = 0.0, theta0 = 0.0, o.trim);
  s.thrust0 = start.status == TrimStatus::kTrimmed ? start.thrust : v.m * model::kGravity;
  s.elevon0 = start.status == TrimStatus::kTrimmed ? start.elevon : 0.0;
  if (start.status == TrimStatus::kTrimmed) s.start_trim = {V0, theta0, trim_variables(v, V0, start)};

  const ObjectiveInfo& info = objective_info(o.objective);
  s.target = {};
  if (info.final_state == FinalState::kLevelFlight || info.final_state == FinalState::kLevelFlightAtAltitude) {
    const TrimPoint level = level_flight_trim(v, o.final_airspeed, o.trim);
    s.target = trim_state(o.final_airspeed, level, level.alpha_out - 0.5 * std::numbers::pi);
    s.level_trim = {o.final_airspeed, s.target[kTheta], trim_variables(v, o.final_airspeed, level)};
  } else if (info.final_state == FinalState::kVerticalClimb) {
    s.target[kW] = o.climb_speed;
  }
  s.target[model::kX] = x0[model::kX];
  s.target[kZ] = info.final_state == FinalState::kLevelFlightAtAltitude ? x0[kZ] - o.altitude_gain : x0[kZ];

  const double guess_time = info.guess_time;
  s.guess.final_time = guess_time;
  s.guess.elevon.assign(o.intervals, 0.0);
  s.guess.thrust.assign(o.intervals, std::min(s.thrust0, model::static_thrust_limit(v)));
  return s;
}

}  // namespace tailsweep::engine
