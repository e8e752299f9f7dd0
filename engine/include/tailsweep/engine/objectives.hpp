// The objectives of a transition as data (docs/model.md section 6): one
// constexpr row per objective with its name, direction, default weights,
// default coarse first solve, target and final state, in the manner of a
// per-node cost table. Code asks the row, never switches over Objective;
// adding an objective adds a row. Angles in rad, speeds m/s, times s.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tailsweep/model/dynamics.hpp"
#include "tailsweep/model/enum_names.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {

/// What a transition asks (values are the HDF5 `objective` flags).
enum class Objective : std::uint8_t {
  kForwardJ1 = 0,     ///< hover to level-flight trim at final_airspeed, fast
  kForwardJ2 = 1,     ///< forward J1 plus a penalty on altitude change
  kForwardJ3 = 2,     ///< hover to a target altitude gain at level-flight pitch, fast
  kBackwardJ1 = 3,    ///< level flight to hover, with an effort term: just finish
  kBackwardJ2 = 4,    ///< backward J1 plus a penalty on altitude change
  kBackwardJ3 = 5,    ///< backward J1 with a heavy time weight
  kHoverClimb = 6,    ///< vertical climb to climb_speed with |theta| held small
  kForwardFlight = 7, ///< level-flight acceleration to final_airspeed (paper 3.5.2)
};

/// Which way a transition goes.
enum class Direction : std::uint8_t {
  kForward = 0,   ///< towards level flight
  kBackward = 1,  ///< towards hover
  kHover = 2,     ///< stays near hover pitch
};

/// The option that is the objective's target (the HDF5 `target` value).
enum class TargetKind : std::uint8_t {
  kFinalAirspeed = 0,  ///< TransitionOptions::final_airspeed, m/s
  kClimbSpeed = 1,     ///< TransitionOptions::climb_speed w_f, m/s (< 0 climbs)
  kAltitudeGain = 2,   ///< TransitionOptions::altitude_gain h(t_f) - h(0), m
  kNone = 3,           ///< no target value (hover is the target)
};

/// The target state X_f.
enum class FinalState : std::uint8_t {
  kLevelFlight = 0,            ///< level-flight trim at final_airspeed, at the start altitude
  kLevelFlightAtAltitude = 1,  ///< level-flight trim at final_airspeed, altitude_gain higher
  kHover = 2,                  ///< at rest, level pitch, at the start altitude
  kVerticalClimb = 3,          ///< w = climb_speed, at the start altitude (unweighted there)
};

/// Weights and targets of an objective; defaults come from the objective's
/// row (default_weights). Weights are >= 0.
struct ObjectiveWeights {
  std::array<double, model::kStateSize> terminal{};  ///< W_1 diagonal on [u, w, q, x, z, theta], SI^-2
  double time = 1.0;                 ///< W_t, 1/s
  double altitude = 0.0;             ///< on the integral of (z - z_0)^2 dt, 1/(m^2 s)
  double smoothness = 0.0;           ///< on sum of squared command steps (normalised)
  double effort = 0.0;               ///< on sum of squared thrust commands / (m g)^2
  /// On the squared body accelerations u_dot^2 + w_dot^2 at t_f with the
  /// realised actuators (equilibrium on arrival), s^4/m^2.
  double accel = 1e3;
  double pitch_accel = 1e3;          ///< on q_dot(t_f)^2, s^4/rad^2
};

/// One objective.
struct ObjectiveInfo {
  Objective objective;
  std::string_view name;        ///< spec and file spelling
  Direction direction;
  ObjectiveWeights weights;     ///< default weights
  /// Default first solve on this many intervals (0: none): faster and
  /// better minima forward, worse ones backward.
  int coarse_intervals;
  TargetKind target;
  std::string_view target_units;  ///< UDUNITS of the target value, "1" for none
  FinalState final_state;
  bool hold_pitch;              ///< |theta| <= hover_pitch_limit on the whole path
  double guess_time;            ///< final time of the default initial guess, s
  bool initial_required;        ///< the spec must give the initial state
  model::State<double> default_initial;  ///< X(0) when the spec gives none
};

namespace objective_detail {
// Speeds (m/s)^-2, pitch rate (rad/s)^-2, pitch rad^-2: with W_t = 1/s, a
// 0.05 m/s speed miss costs as much as 0.25 s of flight time, a 0.3 deg
// pitch miss about 27 ms.
inline constexpr std::array<double, model::kStateSize> kReach{100, 100, 10, 0, 0, 1000};
// Hover must be met closely even against the effort and altitude terms.
inline constexpr std::array<double, model::kStateSize> kReachHover{1000, 1000, 100, 0, 0, 10000};
// Altitude and level pitch, not speed.
inline constexpr std::array<double, model::kStateSize> kReachAltitude{0, 0, 10, 0, 10, 1000};
inline constexpr ObjectiveWeights kForward{kReach, 1.0, 0.0, 1e-3, 0.0};
inline constexpr ObjectiveWeights kBackward{kReachHover, 0.1, 0.0, 0.1, 1.0};
inline constexpr model::State<double> kHoverStart{};
/// Level flight at 15 m/s, pitch -85 deg.
inline constexpr model::State<double> kLevelStart{0, -15, 0, 0, 0, model::deg_to_rad(-85)};
}  // namespace objective_detail

/// Every objective, in the order of its value.
inline constexpr auto kObjectives = [] {
  using namespace objective_detail;
  using D = Direction;
  using T = TargetKind;
  using F = FinalState;
  return std::to_array<ObjectiveInfo>({
      {Objective::kForwardJ1, "forward_J1", D::kForward, kForward, 5, T::kFinalAirspeed, "m s-1",
       F::kLevelFlight, false, 2.5, false, kHoverStart},
      {Objective::kForwardJ2, "forward_J2", D::kForward, {kReach, 1.0, 1.0, 1e-3, 0.0}, 5, T::kFinalAirspeed,
       "m s-1", F::kLevelFlight, false, 2.5, false, kHoverStart},
      {Objective::kForwardJ3, "forward_J3", D::kForward, {kReachAltitude, 1.0, 0.0, 1e-3, 0.0}, 5,
       T::kAltitudeGain, "m", F::kLevelFlightAtAltitude, false, 2.5, false, kHoverStart},
      {Objective::kBackwardJ1, "backward_J1", D::kBackward, kBackward, 0, T::kNone, "1", F::kHover, false, 2.5,
       false, kLevelStart},
      // The climb is tens of metres: a light altitude weight.
      {Objective::kBackwardJ2, "backward_J2", D::kBackward, {kReachHover, 0.1, 0.01, 0.1, 1.0}, 0, T::kNone, "1",
       F::kHover, false, 2.5, false, kLevelStart},
      {Objective::kBackwardJ3, "backward_J3", D::kBackward, {kReachHover, 10.0, 0.0, 1e-3, 0.0}, 0, T::kNone, "1",
       F::kHover, false, 2.5, false, kLevelStart},
      {Objective::kHoverClimb, "hover_climb", D::kHover, kForward, 5, T::kClimbSpeed, "m s-1", F::kVerticalClimb,
       true, 3.0, false, kHoverStart},
      {Objective::kForwardFlight, "forward_flight", D::kForward, kForward, 5, T::kFinalAirspeed, "m s-1",
       F::kLevelFlight, false, 2.5, true, kHoverStart},
  });
}();

/// The row of `o`.
constexpr const ObjectiveInfo& objective_info(Objective o) { return kObjectives[static_cast<std::size_t>(o)]; }

/// The default weights of `o`.
constexpr ObjectiveWeights default_weights(Objective o) { return objective_info(o).weights; }

namespace objective_detail {
constexpr bool rows_in_value_order() {
  for (std::size_t i = 0; i < kObjectives.size(); ++i)
    if (static_cast<std::size_t>(kObjectives[i].objective) != i) return false;
  return true;
}
static_assert(rows_in_value_order(), "kObjectives[i] must describe the objective of value i");
}  // namespace objective_detail

}  // namespace tailsweep::engine

template <>
struct tailsweep::EnumNames<tailsweep::engine::Objective> {
  static constexpr std::array<std::string_view, tailsweep::engine::kObjectives.size()> names = [] {
    std::array<std::string_view, tailsweep::engine::kObjectives.size()> n{};
    for (std::size_t i = 0; i < n.size(); ++i) n[i] = tailsweep::engine::kObjectives[i].name;
    return n;
  }();
};
template <>
struct tailsweep::EnumNames<tailsweep::engine::Direction> {
  static constexpr std::array<std::string_view, 3> names{"forward", "backward", "hover"};
};
template <>
struct tailsweep::EnumNames<tailsweep::engine::TargetKind> {
  static constexpr std::array<std::string_view, 4> names{"final_airspeed", "climb_speed", "altitude_gain", "none"};
};
template <>
struct tailsweep::EnumNames<tailsweep::engine::FinalState> {
  static constexpr std::array<std::string_view, 4> names{"level_flight", "level_flight_at_altitude", "hover",
                                                         "vertical_climb"};
};
