// The record schema of /transitions and /messages (private to the outputs
// layer): every variable, coordinates first, in the order written. The
// writer (transition_groups.cpp) and the schema listing (schema.cpp) read
// it from here and nowhere else.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>

#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/sweep_file.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal::transition_records {

/// A /transitions variable: one element per case.
template <class T>
using CaseVariable = Variable<T, TransitionCase>;

inline constexpr std::array<std::string_view, 1> kCaseDim{"case"};
inline constexpr std::array<std::string_view, 1> kIntervalDim{"interval"};
inline constexpr std::array<std::string_view, 2> kCommandDims{"case", "interval"};
inline constexpr std::array<std::string_view, 1> kMessageDim{"message"};
inline constexpr std::array<std::string_view, 2> kFeasibleFlags{"infeasible", "feasible"};
inline constexpr std::array<std::string_view, 2> kTailFirstFlags{"no_tail_first_flow", "tail_first_flow"};

inline constexpr Field<std::int32_t> kCase = coordinate<std::int32_t>("case", kCaseDim, {"1", "transition case index"});

inline constexpr CaseVariable<std::int32_t> kDesign{
    {"design", {"1", "design index of the case (into /designs)"}, std::nullopt, kCaseDim},
    [](const TransitionCase& c) { return static_cast<std::int32_t>(c.design); }};
inline constexpr CaseVariable<std::int8_t> kObjective{
    {"objective", {"1", "objective of the transition"}, std::nullopt, kCaseDim, enum_names<engine::Objective>()},
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.objective); }};
inline constexpr CaseVariable<std::int8_t> kActuator{
    {"actuator_mode", {"1", "actuator model: ideal, first-order lag or pure delay"}, std::nullopt, kCaseDim,
     enum_names<model::ActuatorMode>()},
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.actuator); }};

/// Initial state and target; angles converted from rad to degree.
inline constexpr std::array<CaseVariable<double>, 7> kInitial{{
    {{"u0", {"m s-1", "initial body-axis velocity u"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.initial[model::kU]; }},
    {{"w0", {"m s-1", "initial body-axis velocity w"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.initial[model::kW]; }},
    {{"q0", {"degree s-1", "initial pitch rate q"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return model::rad_to_deg(c.initial[model::kQ]); }},
    {{"x0", {"m", "initial inertial position x"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.initial[model::kX]; }},
    {{"z0", {"m", "initial inertial position z (down)"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.initial[model::kZ]; }},
    {{"theta0", {"degree", "initial pitch angle theta (0: hover, -90 degree: level flight)"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return model::rad_to_deg(c.initial[model::kTheta]); }},
    {{"target",
      {"1",
       "target of the objective: final airspeed in m s-1 (forward_J1, forward_J2, "
       "forward_flight), climb speed w_f in m s-1, < 0 climbs (hover_climb), altitude gain in m "
       "(forward_J3); not used by backward_J1..J3"},
      kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.target_value; }},
}};

/// Summary of the optimised transition; angles converted from rad to degree.
inline constexpr std::array<CaseVariable<double>, 7> kSummary{{
    {{"t_final", {"s", "final time t_f of the transition"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.result.final_time; }},
    {{"final_error", {"1", "norm of the weighted final-state error, SI"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.result.final_error; }},
    {{"dh_final", {"m", "altitude change h(t_f) - h(0)"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.result.dh_final; }},
    {{"dh_max_loss", {"m", "largest altitude loss, max over t of h(0) - h(t)"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.result.dh_max_loss; }},
    {{"alpha_in_max", {"degree", "largest |alpha_in|, angle of attack in the slipstream"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.alpha_in_max); }},
    {{"alpha_out_max", {"degree", "largest |alpha_out|, free-stream angle of attack"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.alpha_out_max); }},
    {{"q_max", {"degree s-1", "largest |q|, pitch rate"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.q_max); }},
}};

inline constexpr CaseVariable<std::uint8_t> kFeasible{
    {"feasible", {"1", "every bound and path constraint held (1) or not (0)"}, std::nullopt, kCaseDim,
     kFeasibleFlags},
    [](const TransitionCase& c) -> std::uint8_t { return c.result.feasible ? 1 : 0; }};

inline constexpr CaseVariable<std::uint8_t> kTailFirst{
    {"tail_first", {"1", "some sample has axial inflow u_a < 0, where momentum theory does not hold (1)"},
     std::nullopt, kCaseDim, kTailFirstFlags},
    [](const TransitionCase& c) -> std::uint8_t { return c.result.tail_first ? 1 : 0; }};

inline constexpr CaseVariable<std::int8_t> kStatus{
    {"status", {"1", "outcome of the transition optimisation"}, 0, kCaseDim, enum_names<engine::TransitionStatus>()},
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.result.status); }};

/// -1 (no message) is written for every case without one; no _FillValue.
inline constexpr Field<std::int32_t> kMessageId{
    "message_id", {"1", "index of the case's message in /messages/text, -1: none"}, std::nullopt, kCaseDim};

inline constexpr std::array<CaseVariable<std::int32_t>, 2> kCounts{{
    {{"iterations", {"1", "optimiser iterations (gradient evaluations)"}, std::nullopt, kCaseDim},
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.iterations); }},
    {{"evaluations", {"1", "simulations of the trajectory"}, std::nullopt, kCaseDim},
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.evaluations); }},
}};

inline constexpr std::array<CaseVariable<double>, 2> kCost{{
    {{"wall_s", {"s", "wall-clock time of the case"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.result.wall_s; }},
    {{"objective_value", {"1", "value of the objective function at the answer"}, kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.result.objective_value; }},
}};

/// Piecewise-constant commands [case, interval], NaN beyond a case's intervals.
inline constexpr Field<std::int32_t> kInterval =
    coordinate<std::int32_t>("interval", kIntervalDim, {"1", "command interval index"});
inline constexpr Field<double> kElevonCommands{
    "elevon_cmd_k", {"degree", "elevon command of each interval"}, kNaN, kCommandDims};
inline constexpr Field<double> kThrustCommands{
    "thrust_cmd_k", {"N", "total thrust command of each interval"}, kNaN, kCommandDims};

/// Every variable of /transitions, in the order written.
inline constexpr std::tuple kAll{&kCase,     &kDesign, &kObjective, &kActuator, &kInitial,
                                 &kSummary,  &kFeasible, &kTailFirst, &kStatus, &kMessageId,
                                 &kCounts,   &kCost,   &kInterval,  &kElevonCommands, &kThrustCommands};

/// /messages: the distinct non-empty messages of the cases.
inline constexpr Field<std::int32_t> kMessage =
    coordinate<std::int32_t>("message", kMessageDim, {"1", "message index (/transitions/message_id)"});
inline constexpr Field<Text> kText{
    "text", {"", "text of a distinct message of the transition cases"}, std::nullopt, kMessageDim};

/// Every variable of /messages, in the order written.
inline constexpr std::tuple kMessages{&kMessage, &kText};

}  // namespace tailsweep::outputs::internal::transition_records
