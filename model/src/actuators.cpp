// Names of the actuator modes.
#include "tailsweep/model/actuators.hpp"

namespace tailsweep::model {

std::string_view to_string(ActuatorMode mode) {
  switch (mode) {
    case ActuatorMode::kIdeal: return "ideal";
    case ActuatorMode::kLag: return "lag";
    case ActuatorMode::kDelay: return "delay";
  }
  return "unknown";
}

std::optional<ActuatorMode> parse_actuator_mode(std::string_view name) {
  if (name == "ideal") return ActuatorMode::kIdeal;
  if (name == "lag") return ActuatorMode::kLag;
  if (name == "delay") return ActuatorMode::kDelay;
  return std::nullopt;
}

}  // namespace tailsweep::model
