// The result-changing fields of a job's inputs (private to the jobs layer),
// each named once: visit_identity(options, v) calls v(name, value) for
// every field that can change a result. The sizes asserted below make a
// field added to an option struct fail the build here until it is listed
// (or, like a wall-time limit, deliberately left out with a comment).
#pragma once

#include "tailsweep/engine/transition.hpp"
#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::jobs::internal {

static_assert(sizeof(engine::TrimOptions) == 120,
              "TrimOptions changed: list the new field in visit_identity (identity_fields.hpp), then update this size");
static_assert(sizeof(engine::ObjectiveWeights) == 96,
              "ObjectiveWeights changed: list the new field in visit_identity (identity_fields.hpp), then update "
              "this size");
static_assert(sizeof(engine::TransitionOptions) == 448,
              "TransitionOptions changed: list the new field in visit_identity (identity_fields.hpp), then update "
              "this size");
static_assert(sizeof(model::Vehicle) == 27 * sizeof(double),
              "Vehicle changed: its parameters are hashed through model::parameter_table(); add the new one there");

template <class Visitor>
void visit_identity(const engine::TrimOptions& o, Visitor&& v) {
  v("trim.method", o.method);
  v("trim.trim_threshold", o.trim_threshold);
  v("trim.no_trim_threshold", o.no_trim_threshold);
  v("trim.polish_tolerance", o.polish_tolerance);
  v("trim.max_tries", o.max_tries);
  v("trim.no_trim_tries", o.no_trim_tries);
  v("trim.newton_max_iterations", o.newton_max_iterations);
  v("trim.elevon_limit_rad", o.elevon_limit_rad);
  v("trim.alpha_limit_rad", o.alpha_limit_rad);
  v("trim.curve_alpha_samples", o.curve_alpha_samples);
  v("trim.curve_thrust_samples", o.curve_thrust_samples);
  v("trim.curve_tolerance", o.curve_tolerance);
  v("trim.curve_min_cell", o.curve_min_cell);
  v("trim.no_trim_residual", o.no_trim_residual);
  v("trim.paper_max_evaluations", o.paper_max_evaluations);
  v("trim.paper_population", o.paper_population);
  v("trim.seed", o.seed);
  // time_limit_s left out: a wall-time limit, not an input of the result.
}

template <class Visitor>
void visit_identity(const engine::ObjectiveWeights& w, Visitor&& v) {
  v("weights.terminal", w.terminal);
  v("weights.time", w.time);
  v("weights.altitude", w.altitude);
  v("weights.smoothness", w.smoothness);
  v("weights.effort", w.effort);
  v("weights.accel", w.accel);
  v("weights.pitch_accel", w.pitch_accel);
}

template <class Visitor>
void visit_identity(const engine::TransitionOptions& o, Visitor&& v) {
  v("objective", o.objective);
  v("actuator", o.actuator);
  v("initial", o.initial);
  v("intervals", o.intervals);
  v("coarse_intervals", o.coarse_intervals);
  v("substeps", o.substeps);
  v("final_airspeed", o.final_airspeed);
  v("climb_speed", o.climb_speed);
  v("altitude_gain", o.altitude_gain);
  v("pitch_min", o.pitch_min);
  v("pitch_max", o.pitch_max);
  v("hover_pitch_limit", o.hover_pitch_limit);
  v("weights", o.weights.has_value());
  if (o.weights) visit_identity(*o.weights, v);
  v("min_final_time", o.min_final_time);
  v("max_final_time", o.max_final_time);
  v("max_iterations", o.max_iterations);
  v("barrier", o.barrier);
  v("barrier_weight", o.barrier_weight);
  v("hard_terminal", o.hard_terminal);
  v("solver", o.solver);
  // time_limit_s left out: a wall-time limit, not an input of the result.
  v("tolerance", o.tolerance);
  v("target_tolerance", o.target_tolerance);
  visit_identity(o.trim, v);
  v("equilibrium_accel", o.equilibrium_accel);
  v("equilibrium_pitch_accel", o.equilibrium_pitch_accel);
  v("optimality_tolerance", o.optimality_tolerance);
  v("starts", o.starts);
  v("seed", o.seed);
}

/// Every parameter of the vehicle, by its model.md symbol.
template <class Visitor>
void visit_identity(const model::Vehicle& vehicle, Visitor&& v) {
  for (const model::ParameterInfo& p : model::parameter_table()) v(p.key, vehicle.*(p.member));
}

}  // namespace tailsweep::jobs::internal
