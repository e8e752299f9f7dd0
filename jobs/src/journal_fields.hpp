// The fields of the journalled records (private to the jobs layer), each
// named once: visit_fields(record, v) calls v(name, field) for every field
// in order, with `record` const (encode) or not (decode). The journal's
// codec and its layout version both come from this one list.
#pragma once

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::jobs::internal {

/// A trim point of a static column.
template <class Point, class Visitor>
  requires std::is_same_v<std::remove_const_t<Point>, engine::TrimPoint>
void visit_fields(Point& p, Visitor&& v) {
  v("alpha_out", p.alpha_out);
  v("alpha_in", p.alpha_in);
  v("elevon", p.elevon);
  v("thrust", p.thrust);
  v("flight_path", p.flight_path);
  v("residual", p.residual);
  v("iterations", p.iterations);
  v("roots", p.roots);
  v("status", p.status);
}

/// A transition case with its result, commands, trajectory and sensitivities.
template <class Case, class Visitor>
  requires std::is_same_v<std::remove_const_t<Case>, outputs::TransitionCase>
void visit_fields(Case& c, Visitor&& v) {
  auto& r = c.result;
  v("design", c.design);
  v("objective", c.objective);
  v("actuator", c.actuator);
  v("initial", c.initial);
  v("target_value", c.target_value);
  v("status", r.status);
  v("message", r.message);
  v("target", r.target);
  v("final_time", r.final_time);
  v("final_error", r.final_error);
  v("dh_final", r.dh_final);
  v("dh_max_loss", r.dh_max_loss);
  v("alpha_in_max", r.alpha_in_max);
  v("alpha_out_max", r.alpha_out_max);
  v("q_max", r.q_max);
  v("final_accel", r.final_accel);
  v("final_pitch_accel", r.final_pitch_accel);
  v("optimality", r.optimality);
  v("starts_tried", r.starts_tried);
  v("best_start", r.best_start);
  v("objective_value", r.objective_value);
  v("wall_s", r.wall_s);
  v("feasible", r.feasible);
  v("tail_first", r.tail_first);
  v("iterations", r.iterations);
  v("evaluations", r.evaluations);
  v("commands.elevon", r.commands.elevon);
  v("commands.thrust", r.commands.thrust);
  v("commands.final_time", r.commands.final_time);
  auto& t = r.trajectory;
  v("trajectory.time", t.time);
  v("trajectory.state", t.state);
  v("trajectory.thrust_cmd", t.thrust_cmd);
  v("trajectory.elevon_cmd", t.elevon_cmd);
  v("trajectory.thrust", t.thrust);
  v("trajectory.elevon", t.elevon);
  v("trajectory.thrust_limit", t.thrust_limit);
  v("trajectory.alpha_in", t.alpha_in);
  v("trajectory.alpha_out", t.alpha_out);
  v("trajectory.airspeed", t.airspeed);
  auto& s = c.sensitivity;
  v("sensitivity.valid", s.valid);
  v("sensitivity.active", s.active);
  v("sensitivity.d_objective", s.d_objective);
  v("sensitivity.d_t_final", s.d_t_final);
  v("sensitivity.d_dh_final", s.d_dh_final);
  v("sensitivity.d_dh_max_loss", s.d_dh_max_loss);
}

}  // namespace tailsweep::jobs::internal
