// Curves of a vehicle's model for the paper's Figs. 4, 5 and 8, evaluated by
// the model code itself so that the figures show what the engine computes.
#pragma once

#include <nlohmann/json.hpp>

#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::cli {

/// JSON object with, in file units (angles in degrees):
/// * `alpha` (degree, -180..180), `CL`, `CD`, `Cm` at zero elevon and
///   `sigma` (the stall blend): docs/model.md eqs. 3.1-3.4;
/// * `axial_inflow` (m s-1, 0..30) and `thrust_limit` (N, both propellers):
///   eq. 4.1;
/// * `step`: responses to a step of the thrust command (0 to 2 T_cap, N) and
///   of the elevon command (0 to 25 degree) at `step.t_step` s, per actuator
///   mode (`ideal`, `lag`, `delay`; eqs. 4.3-4.4) on `step.time` (s).
/// Every array also has its units under `units`.
nlohmann::ordered_json model_curves(const model::Vehicle& v);

}  // namespace tailsweep::cli
