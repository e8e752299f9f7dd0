// Parameter derivatives of a transition's set-up (private to the engine):
// the start actuators and the target state move with the vehicle parameters
// through the trims they come from, by the implicit function theorem at the
// trims' stored roots, so that a perturbed problem needs no new trims.
#pragma once

#include <array>
#include <cstddef>

#include "tailsweep/engine/transition.hpp"

namespace tailsweep::engine::internal {

/// d(set-up) / dp per struct unit of every parameter of
/// model::parameter_table(): thrust0 (N), elevon0 (rad) and the target state
/// (u, w in m/s, theta in rad; the other components do not move). NaN for
/// every parameter where the level-flight trim's system is singular.
struct SetupDerivatives {
  std::array<double, model::kParameterCount> thrust0{}, elevon0{};
  std::array<model::State<double>, model::kParameterCount> target{};
};

/// The derivatives of `s` = transition_setup(v, o). The start trim at
/// (V0, theta0): R(y; p) = 0 solved for dy/dp by least squares, minimum
/// norm (in hover alpha_out drops out of R and of the thrust, and R_p need
/// not lie in the range of R_y: the residual the trim engine accepts). The level
/// trim: R(y, theta; p) = 0 with theta = alpha_out - pi/2 (flight-path angle
/// 0), four equations in (alpha_out, elevon, throttle, theta). Without a
/// start trim thrust0 = m g.
SetupDerivatives setup_derivatives(const model::Vehicle& v, const TransitionSetup& s);

/// `s` moved to first order by `delta` struct units of parameter `j`.
TransitionSetup moved_setup(const TransitionSetup& s, const SetupDerivatives& d, std::size_t j, double delta);

}  // namespace tailsweep::engine::internal
