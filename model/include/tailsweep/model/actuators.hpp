// Actuator models between commanded and realised thrust and elevon
// (docs/model.md section 4): ideal, first-order lag, pure transport delay.
#pragma once

#include <array>
#include <string_view>

#include "tailsweep/model/enum_names.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::model {

/// Values are the HDF5 `actuator_mode` flags.
enum class ActuatorMode : int { kIdeal = 0, kLag = 1, kDelay = 2 };

}  // namespace tailsweep::model

/// File/spec spelling of the modes.
template <>
struct tailsweep::EnumNames<tailsweep::model::ActuatorMode> {
  static constexpr std::array<std::string_view, 3> names{"ideal", "lag", "delay"};
};

namespace tailsweep::model {

/// Realised actuator values: total thrust (N) and elevon (rad).
template <class S>
struct Actuators {
  S thrust;
  S elevon;
};

/// Rates of the realised values under the first-order lags
/// T_dot = w_T (T_cmd - T), de_dot = w_de (de_cmd - de); units N/s, rad/s.
template <class S, class P>
Actuators<S> lag_rates(const BasicVehicle<P>& v, const Actuators<S>& realised, const Actuators<S>& command) {
  return {v.w_T * (command.thrust - realised.thrust), v.w_de * (command.elevon - realised.elevon)};
}

// The `delay` mode (realised = the command of tau seconds earlier) needs no
// function: the transition integrator aligns its steps with the delayed
// command switches (engine/src/transition_problem.cpp).

}  // namespace tailsweep::model
