// /transitions and /messages (transition_groups.hpp): the [case] variable
// tables, the message deduplication and the command arrays.
#include "transition_groups.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "tailsweep/model/units.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {
namespace {

using engine::TransitionStatus;

constexpr std::size_t kActuatorModes = 3;     // model::ActuatorMode ideal lag delay
constexpr std::size_t kTransitionStatuses = 6;  // engine::TransitionStatus not_run .. error

std::string actuator_meanings() {
  std::vector<std::string_view> names;
  for (std::size_t m = 0; m < kActuatorModes; ++m)
    names.push_back(model::to_string(static_cast<model::ActuatorMode>(m)));
  return joined(names);
}

std::string transition_status_meanings() {
  std::vector<std::string_view> names;
  for (std::size_t s = 0; s < kTransitionStatuses; ++s)
    names.emplace_back(engine::to_string(static_cast<TransitionStatus>(s)));
  return joined(names);
}

/// A /transitions variable: one element per case.
template <class T>
using CaseVariable = Variable<T, TransitionCase>;

constexpr CaseVariable<std::int32_t> kCaseDesign{
    "design", {"1", "design index of the case (into /designs)"}, std::nullopt,
    [](const TransitionCase& c) { return static_cast<std::int32_t>(c.design); }};
constexpr CaseVariable<std::int8_t> kCaseObjective{
    "objective", {"1", "objective of the transition"}, std::nullopt,
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.objective); }};
constexpr CaseVariable<std::int8_t> kCaseActuator{
    "actuator_mode", {"1", "actuator model: ideal, first-order lag or pure delay"}, std::nullopt,
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.actuator); }};

/// Initial state and target; angles converted from rad to degree.
constexpr std::array<CaseVariable<double>, 7> kCaseInitial{{
    {"u0", {"m s-1", "initial body-axis velocity u"}, kNaN,
     [](const TransitionCase& c) { return c.initial[model::kU]; }},
    {"w0", {"m s-1", "initial body-axis velocity w"}, kNaN,
     [](const TransitionCase& c) { return c.initial[model::kW]; }},
    {"q0", {"degree s-1", "initial pitch rate q"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.initial[model::kQ]); }},
    {"x0", {"m", "initial inertial position x"}, kNaN,
     [](const TransitionCase& c) { return c.initial[model::kX]; }},
    {"z0", {"m", "initial inertial position z (down)"}, kNaN,
     [](const TransitionCase& c) { return c.initial[model::kZ]; }},
    {"theta0", {"degree", "initial pitch angle theta (0: hover, -90 degree: level flight)"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.initial[model::kTheta]); }},
    {"target",
     {"1",
      "target of the objective: final airspeed in m s-1 (forward_J1, forward_J2, "
      "forward_flight), climb speed w_f in m s-1, < 0 climbs (hover_climb), altitude gain in m "
      "(forward_J3); not used by backward_J1..J3"},
     kNaN, [](const TransitionCase& c) { return c.target_value; }},
}};

/// Summary of the optimised transition; angles converted from rad to degree.
constexpr std::array<CaseVariable<double>, 10> kCaseSummary{{
    {"t_final", {"s", "final time t_f of the transition"}, kNaN,
     [](const TransitionCase& c) { return c.result.final_time; }},
    {"final_error", {"1", "norm of the weighted final-state error, SI"}, kNaN,
     [](const TransitionCase& c) { return c.result.final_error; }},
    {"dh_final", {"m", "altitude change h(t_f) - h(0)"}, kNaN,
     [](const TransitionCase& c) { return c.result.dh_final; }},
    {"dh_max_loss", {"m", "largest altitude loss, max over t of h(0) - h(t)"}, kNaN,
     [](const TransitionCase& c) { return c.result.dh_max_loss; }},
    {"alpha_in_max", {"degree", "largest |alpha_in|, angle of attack in the slipstream"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.alpha_in_max); }},
    {"alpha_out_max", {"degree", "largest |alpha_out|, free-stream angle of attack"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.alpha_out_max); }},
    {"q_max", {"degree s-1", "largest |q|, pitch rate"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.q_max); }},
    {"final_accel",
     {"m s-2", "|(du/dt, dw/dt)| at t_f from the final state and the realised actuators (equilibrium on arrival)"},
     kNaN, [](const TransitionCase& c) { return c.result.final_accel; }},
    {"final_pitch_accel", {"degree s-2", "|dq/dt| at t_f from the final state and the realised actuators"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.final_pitch_accel); }},
    {"optimality",
     {"1", "first-order optimality at the answer: projected Lagrangian gradient, infinity norm over the scaled "
           "variables, relative to max(1, |J|)"},
     kNaN, [](const TransitionCase& c) { return c.result.optimality; }},
}};

constexpr CaseVariable<std::uint8_t> kCaseFeasible{
    "feasible", {"1", "every bound and path constraint held (1) or not (0)"}, std::nullopt,
    [](const TransitionCase& c) -> std::uint8_t { return c.result.feasible ? 1 : 0; }};
constexpr std::array<std::uint8_t, 2> kFeasibleFlagValues{0, 1};
constexpr std::string_view kFeasibleFlagMeanings = "infeasible feasible";

constexpr CaseVariable<std::uint8_t> kCaseTailFirst{
    "tail_first", {"1", "some sample has axial inflow u_a < 0, where momentum theory does not hold (1)"},
    std::nullopt, [](const TransitionCase& c) -> std::uint8_t { return c.result.tail_first ? 1 : 0; }};
constexpr std::string_view kTailFirstFlagMeanings = "no_tail_first_flow tail_first_flow";

constexpr CaseVariable<std::int8_t> kCaseStatus{
    "status", {"1", "outcome of the transition optimisation"}, 0,
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.result.status); }};

constexpr std::array<CaseVariable<std::int32_t>, 3> kCaseCounts{{
    {"iterations", {"1", "optimiser iterations (gradient evaluations)"}, std::nullopt,
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.iterations); }},
    {"evaluations", {"1", "simulations of the trajectory"}, std::nullopt,
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.evaluations); }},
    {"starts_tried", {"1", "starts of the multi-start search that were solved"}, std::nullopt,
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.starts_tried); }},
}};

constexpr CaseVariable<std::int8_t> kCaseBestStart{
    "best_start", {"1", "which start of the multi-start search gave the answer"}, std::nullopt,
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.result.best_start); }};

constexpr std::array<CaseVariable<double>, 2> kCaseCost{{
    {"wall_s", {"s", "wall-clock time of the case"}, kNaN,
     [](const TransitionCase& c) { return c.result.wall_s; }},
    {"objective_value", {"1", "value of the objective function at the answer"}, kNaN,
     [](const TransitionCase& c) { return c.result.objective_value; }},
}};

/// Creates /messages under `file` from the distinct non-empty messages, in
/// order of first appearance by case index; returns each case's message_id
/// (-1: none).
std::vector<std::int32_t> write_messages(hid_t file,
                                         const std::vector<std::optional<TransitionCase>>& cases) {
  std::vector<std::int32_t> ids(cases.size(), -1);
  std::vector<std::string> texts;
  std::map<std::string_view, std::int32_t> known;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (!cases[k] || cases[k]->result.message.empty()) continue;
    const std::string& text = cases[k]->result.message;
    const auto [it, inserted] = known.try_emplace(text, static_cast<std::int32_t>(texts.size()));
    if (inserted) texts.push_back(text);
    ids[k] = it->second;
  }
  Handle group = create_group(file, "messages");
  Handle message = create_coordinate<std::int32_t>(group.id(), "message", indices(texts.size()),
                                                   {"1", "message index (/transitions/message_id)"});
  // Text has no units.
  Handle text = write_string_array(group.id(), "text", texts);
  set_attribute(text.id(), "long_name", "text of a distinct message of the transition cases");
  attach_dimension_scale(text.id(), message.id(), 0);
  return ids;
}

}  // namespace

void write_transition_rows(hid_t file, hid_t group,
                           const std::vector<std::optional<TransitionCase>>& rows) {
  const std::vector<std::int32_t> message_ids = write_messages(file, rows);
  const std::size_t n_cases = rows.size();
  Handle cases = create_coordinate<std::int32_t>(group, "case", indices(n_cases),
                                                 {"1", "transition case index"});
  const hid_t c = cases.id();
  write_row_variable(group, c, kCaseDesign, rows);
  Handle objective = write_row_variable(group, c, kCaseObjective, rows);
  set_flags<std::int8_t>(objective.id(), flag_values<std::int8_t>(engine::kObjectiveNames.size()),
                         joined(engine::kObjectiveNames));
  Handle actuator = write_row_variable(group, c, kCaseActuator, rows);
  set_flags<std::int8_t>(actuator.id(), flag_values<std::int8_t>(kActuatorModes), actuator_meanings());
  for (const auto& variable : kCaseInitial) write_row_variable(group, c, variable, rows);
  for (const auto& variable : kCaseSummary) write_row_variable(group, c, variable, rows);
  Handle feasible = write_row_variable(group, c, kCaseFeasible, rows);
  set_flags<std::uint8_t>(feasible.id(), kFeasibleFlagValues, kFeasibleFlagMeanings);
  Handle tail_first = write_row_variable(group, c, kCaseTailFirst, rows);
  set_flags<std::uint8_t>(tail_first.id(), kFeasibleFlagValues, kTailFirstFlagMeanings);
  Handle status = write_row_variable(group, c, kCaseStatus, rows);
  set_flags<std::int8_t>(status.id(), flag_values<std::int8_t>(kTransitionStatuses),
                         transition_status_meanings());
  // -1 (no message) is written for every case without one; no _FillValue.
  Handle message_id = create_variable<std::int32_t>(
      group, "message_id", {c}, {"1", "index of the case's message in /messages/text, -1: none"},
      std::nullopt);
  write_dataset<std::int32_t>(message_id.id(), message_ids);
  for (const auto& variable : kCaseCounts) write_row_variable(group, c, variable, rows);
  Handle best_start = write_row_variable(group, c, kCaseBestStart, rows);
  set_flags<std::int8_t>(best_start.id(), flag_values<std::int8_t>(engine::kStartKindNames.size()),
                         joined(engine::kStartKindNames));
  for (const auto& variable : kCaseCost) write_row_variable(group, c, variable, rows);

  // Piecewise-constant commands [case, interval], NaN beyond a case's intervals.
  std::size_t n_intervals = 0;
  for (const auto& row : rows) {
    if (row) n_intervals = std::max({n_intervals, row->result.commands.elevon.size(),
                                     row->result.commands.thrust.size()});
  }
  Handle interval = create_coordinate<std::int32_t>(group, "interval", indices(n_intervals),
                                                    {"1", "command interval index"});
  const auto write_commands = [&](const char* name, const Metadata& metadata, auto command) {
    std::vector<double> values(n_cases * n_intervals, kNaN);
    for (std::size_t k = 0; k < n_cases; ++k) {
      if (!rows[k]) continue;
      const std::vector<double>& steps = command(rows[k]->result.commands);
      for (std::size_t i = 0; i < steps.size(); ++i) values[k * n_intervals + i] = steps[i];
    }
    Handle variable = create_variable<double>(group, name, {c, interval.id()}, metadata, kNaN);
    write_dataset<double>(variable.id(), values);
  };
  write_commands("elevon_cmd_k", {"degree", "elevon command of each interval"},
                 [](const engine::Commands& commands) {
                   std::vector<double> degrees(commands.elevon.size());
                   std::ranges::transform(commands.elevon, degrees.begin(), model::rad_to_deg);
                   return degrees;
                 });
  write_commands("thrust_cmd_k", {"N", "total thrust command of each interval"},
                 [](const engine::Commands& commands) { return commands.thrust; });
}


}  // namespace tailsweep::outputs::internal
