// write_synthetic_file OUT.h5: writes a small sweep file (2 designs, 5
// pitches x 7 airspeeds) with a plausible synthetic envelope and 3 synthetic
// transition cases (a forward and a backward transition, a hover climb)
// through SweepWriter, for the Python reader test
// (tests/tools/test_envelope_file.py) and the plot scripts. Needs no engine:
// trims, envelopes and trajectories are made up here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/sweep_file.hpp"
#include "test_support.hpp"

namespace {

using tailsweep::engine::Envelope;
using tailsweep::engine::Objective;
using tailsweep::engine::TransitionStatus;
using tailsweep::model::ActuatorMode;
using tailsweep::engine::TrimPoint;
using tailsweep::engine::TrimStatus;
using tailsweep::model::deg_to_rad;
using tailsweep::model::kGravity;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Trimmable airspeeds of a pitch row, m/s: roughly the reference vehicle's
/// corridor (hover at theta = 0 up to ~12 m/s, level flight at -90 degree
/// from ~11 m/s), a heavier design (1) has a narrower one.
bool trims(double pitch_deg, double airspeed_mps, std::size_t design) {
  const double s = -pitch_deg / 90.0;
  const double low = std::max(0.0, 20.0 * s - 4.0) + 1.5 * static_cast<double>(design);
  const double high = 10.0 + 15.0 * s - 2.0 * static_cast<double>(design);
  return airspeed_mps >= low && airspeed_mps <= high;
}

TrimPoint synthetic_trim(double pitch_deg, double airspeed_mps, double mass_kg, bool trimmed,
                         bool near_boundary) {
  TrimPoint point;
  if (!trimmed) {
    point.alpha_out = point.alpha_in = point.elevon = point.thrust = point.flight_path = kNaN;
    point.residual = near_boundary ? 1e-3 : 0.5;
    point.iterations = 60;
    point.status = near_boundary ? TrimStatus::kUndecided : TrimStatus::kNoTrim;
    return point;
  }
  const double alpha_deg = std::clamp((pitch_deg + 90.0) * (1.0 - airspeed_mps / 40.0), -90.0, 90.0);
  const double c = std::cos(deg_to_rad(pitch_deg));
  point.alpha_out = deg_to_rad(alpha_deg);
  point.alpha_in = deg_to_rad(alpha_deg * (0.3 + 0.02 * airspeed_mps));
  point.elevon = deg_to_rad(-5.0 + 0.4 * airspeed_mps - 0.05 * (pitch_deg + 90.0));
  point.thrust = mass_kg * kGravity * (0.35 + 0.65 * c * c) + 0.01 * airspeed_mps * airspeed_mps;
  point.flight_path = deg_to_rad(pitch_deg + 90.0 - alpha_deg);
  point.residual = 1e-14;
  point.iterations = 6;
  point.status = TrimStatus::kTrimmed;
  return point;
}

/// Envelope of a [pitch][airspeed] trimmed grid whose runs end at grid
/// airspeeds (a synthetic grid has no trim equations to refine them on).
/// Pitch in degree, the grid's unit.
Envelope envelope_of(const std::vector<std::vector<bool>>& trimmed, const std::vector<double>& pitch_deg,
                     const std::vector<double>& airspeed) {
  std::vector<std::vector<tailsweep::engine::AirspeedInterval>> rows(pitch_deg.size());
  for (std::size_t p = 0; p < pitch_deg.size(); ++p)
    for (std::size_t a = 0; a < airspeed.size(); ++a) {
      if (!trimmed[p][a]) continue;
      if (a == 0 || !trimmed[p][a - 1]) rows[p].push_back({airspeed[a], airspeed[a]});
      rows[p].back().hi = airspeed[a];
    }
  return tailsweep::engine::make_envelope(pitch_deg, rows);
}

/// 0 at s <= 0 rising smoothly to 1 at s >= 1.
double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

/// Shape of a synthetic transition: pitch and airspeed move smoothly from
/// their start to their end values over t_f, and so does the flight-path
/// angle (with a small bump in the middle).
struct Manoeuvre {
  Objective objective;
  ActuatorMode actuator;
  TransitionStatus status;
  const char* message;
  double t_final;                  ///< s
  double theta0_deg, theta1_deg;   ///< pitch at start and end
  double v0, v1;                   ///< airspeed at start and end, m/s
  double gamma0_deg, gamma1_deg;   ///< flight-path angle at start and end (90: climbing vertically)
  double target;                   ///< the objective's target value
};

/// A synthetic TransitionCase of `m` for a vehicle of `mass_kg`: RK-free
/// kinematics (x, z integrated from the airspeed and flight path), body
/// velocities from the pitch, a first-order lag (0.08 s) between the
/// piecewise-constant commands and the realised actuators.
tailsweep::outputs::TransitionCase synthetic_transition(std::size_t design, double mass_kg,
                                                        const Manoeuvre& m) {
  tailsweep::outputs::TransitionCase c;
  c.design = design;
  c.objective = m.objective;
  c.actuator = m.actuator;
  c.target_value = m.target;
  auto& r = c.result;
  r.status = m.status;
  r.message = m.message;
  r.final_time = m.t_final;
  r.feasible = m.status == TransitionStatus::kConverged;
  r.iterations = 37;
  r.evaluations = 52;
  r.wall_s = 0.8;
  r.objective_value = m.t_final + 0.01;
  r.final_error = m.status == TransitionStatus::kConverged ? 0.01 : 0.4;

  constexpr int kIntervals = 20;
  constexpr int kSubsteps = 10;
  const double weight = mass_kg * kGravity;
  for (int k = 0; k < kIntervals; ++k) {
    const double s = (k + 0.5) / kIntervals;
    const double ramp = smoothstep(s);
    r.commands.thrust.push_back(weight * (1.05 - 0.55 * std::abs(std::sin(std::numbers::pi * ramp))));
    r.commands.elevon.push_back(deg_to_rad(-12.0 * std::sin(2 * std::numbers::pi * s)));
  }
  r.commands.final_time = m.t_final;

  tailsweep::engine::Trajectory& t = r.trajectory;
  const double dt = m.t_final / (kIntervals * kSubsteps);
  double x = 0.0;
  double z = 0.0;
  double thrust = r.commands.thrust.front();
  double elevon = r.commands.elevon.front();
  double h_min = 0.0;
  for (int i = 0; i <= kIntervals * kSubsteps; ++i) {
    const double time = i * dt;
    const double s = time / m.t_final;
    const double ramp = smoothstep(s);
    const double theta = deg_to_rad(m.theta0_deg + (m.theta1_deg - m.theta0_deg) * ramp);
    const double dramp = 6.0 * s * (1.0 - s) / m.t_final;
    const double q = deg_to_rad((m.theta1_deg - m.theta0_deg) * dramp);
    const double v = m.v0 + (m.v1 - m.v0) * ramp;
    const double gamma = deg_to_rad(m.gamma0_deg + (m.gamma1_deg - m.gamma0_deg) * ramp +
                                    4.0 * std::sin(std::numbers::pi * s));
    // Direction of flight (x_dot, z_dot) / V = (cos gamma, -sin gamma) in body
    // axes: the inverse of x_dot = u cos(theta) + w sin(theta),
    // z_dot = -u sin(theta) + w cos(theta).
    const double u_dir = std::cos(gamma) * std::cos(theta) + std::sin(gamma) * std::sin(theta);
    const double w_dir = std::cos(gamma) * std::sin(theta) - std::sin(gamma) * std::cos(theta);
    const double x_dot = v * std::cos(gamma);
    const double z_dot = -v * std::sin(gamma);
    const double u = v * u_dir;
    const double w = v * w_dir;
    // Wing axes: chord x_a = -z_b, normal z_a = x_b (defined also at V = 0).
    const double alpha_out = std::atan2(u_dir, -w_dir);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(i / kSubsteps), kIntervals - 1);
    const double lag = 1.0 - std::exp(-dt / 0.08);
    thrust += lag * (r.commands.thrust[k] - thrust);
    elevon += lag * (r.commands.elevon[k] - elevon);
    const double limit = 1.4 * weight - 0.02 * v * v;
    t.time.push_back(time);
    t.state.push_back({u, w, q, x, z, theta});
    t.thrust_cmd.push_back(r.commands.thrust[k]);
    t.elevon_cmd.push_back(r.commands.elevon[k]);
    t.thrust.push_back(std::min(thrust, limit));
    t.elevon.push_back(elevon);
    t.thrust_limit.push_back(limit);
    t.alpha_out.push_back(alpha_out);
    t.alpha_in.push_back(alpha_out * (0.25 + 0.02 * v));
    t.airspeed.push_back(v);
    r.alpha_in_max = std::max(r.alpha_in_max, std::abs(t.alpha_in.back()));
    r.alpha_out_max = std::max(r.alpha_out_max, std::abs(alpha_out));
    r.q_max = std::max(r.q_max, std::abs(q));
    h_min = std::min(h_min, -z);
    x += x_dot * dt;
    z += z_dot * dt;
  }
  c.initial = t.state.front();
  r.dh_final = -t.state.back()[tailsweep::model::kZ];
  r.dh_max_loss = -h_min;
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.h5\n", argv[0]);
    return 2;
  }
  namespace outputs = tailsweep::outputs;
  outputs::DesignTable designs;
  designs.count = 2;
  designs.names = {"m", "T_cap"};
  designs.units = {"kg", "N"};
  designs.values = {{0.87, 1.05}, {6.25, 6.25}};
  outputs::StaticAxes axes;
  axes.pitch_deg = {-100.0, -72.5, -45.0, -17.5, 10.0};
  for (int a = 0; a < 7; ++a) axes.airspeed_mps.push_back(26.0 * a / 6.0);
  const std::size_t n_pitch = axes.pitch_deg.size();
  const std::size_t n_airspeed = axes.airspeed_mps.size();

  try {
    // Cases: a forward transition (hover to level flight at 12 m/s), a
    // backward one that did not converge, a hover climb.
    const Manoeuvre manoeuvres[] = {
        {Objective::kForwardJ1, ActuatorMode::kLag, TransitionStatus::kConverged, "", 2.6, 0.0,
         -82.0, 0.0, 12.0, 0.0, 0.0, 12.0},
        {Objective::kBackwardJ1, ActuatorMode::kIdeal, TransitionStatus::kNotConverged,
         "iteration limit reached", 3.4, -82.0, 0.0, 12.0, 0.5, 0.0, 0.0, 0.0},
        {Objective::kHoverClimb, ActuatorMode::kDelay, TransitionStatus::kInfeasible,
         "pitch bound violated", 2.0, 0.0, -6.0, 0.0, 8.0, 90.0, 86.0, -8.0},
    };
    outputs::SweepWriter writer(argv[1], designs, axes, outputs::TransitionAxes{3}, 4);
    std::vector<std::thread> workers;
    for (std::size_t d = 0; d < designs.count; ++d) {
      workers.emplace_back([&, d] {
        std::vector<std::vector<bool>> trimmed(n_pitch, std::vector<bool>(n_airspeed));
        for (std::size_t a = 0; a < n_airspeed; ++a) {
          std::vector<TrimPoint> column;
          for (std::size_t p = 0; p < n_pitch; ++p) {
            const double pitch = axes.pitch_deg[p];
            const double v = axes.airspeed_mps[a];
            trimmed[p][a] = trims(pitch, v, d);
            const bool near = trims(pitch, v - 1.5, d) || trims(pitch, v + 1.5, d);
            column.push_back(synthetic_trim(pitch, v, designs.values[0][d], trimmed[p][a], near));
          }
          // Design 1 leaves its fastest column unrun: those points keep the fill values.
          if (!(d == 1 && a + 1 == n_airspeed)) writer.submit_static_column(d, a, std::move(column));
        }
        writer.submit_envelope(d, envelope_of(trimmed, axes.pitch_deg, axes.airspeed_mps));
      });
    }
    // The transition cases arrive out of order.
    workers.emplace_back([&] {
      for (std::size_t k : {2u, 0u, 1u}) {
        writer.submit_transition(k, synthetic_transition(k % 2, designs.values[0][k % 2], manoeuvres[k]));
      }
    });
    for (std::thread& worker : workers) worker.join();

    outputs::RunInfo info = outputs::test::test_run_info(
        "synthetic static envelope (tests/outputs/write_synthetic_file.cpp)");
    info.source = "tailsweep write_synthetic_file";
    info.spec_json = R"({"static": {"pitch_deg": [-100, 10, 5], "airspeed_mps": [0, 26, 7]}})";
    info.vehicle_json = R"({"m": 0.87, "T_cap": 6.25})";
    info.job_counts = {{"ok", 13}};  // 14 columns, one left unrun
    writer.finish(info);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_synthetic_file: %s\n", e.what());
    return 1;
  }
  return 0;
}
