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

/// Initial state; angles converted from rad to degree.
inline constexpr std::array<CaseVariable<double>, 6> kInitial{{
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
}};

/// The objective's target, split by its unit: a speed or an altitude gain.
inline constexpr std::array<CaseVariable<double>, 2> kTarget{{
    {{"target_speed",
      {"m s-1",
       "target speed of the objective: final airspeed (forward_J1, forward_J2, forward_flight) or climb "
       "speed w_f, < 0 climbs (hover_climb); NaN for the other objectives"},
      kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.objective == engine::Objective::kForwardJ3 ? kNaN : c.target_value; }},
    {{"target_altitude_gain", {"m", "target altitude gain of forward_J3; NaN for the other objectives"}, kNaN,
      kCaseDim},
     [](const TransitionCase& c) { return c.objective == engine::Objective::kForwardJ3 ? c.target_value : kNaN; }},
}};

/// Summary of the optimised transition; angles converted from rad to degree.
inline constexpr std::array<CaseVariable<double>, 10> kSummary{{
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
    {{"final_accel",
      {"m s-2", "|(du/dt, dw/dt)| at t_f from the final state and the realised actuators (equilibrium on arrival)"},
      kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.result.final_accel; }},
    {{"final_pitch_accel", {"degree s-2", "|dq/dt| at t_f from the final state and the realised actuators"}, kNaN,
      kCaseDim},
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.final_pitch_accel); }},
    {{"optimality",
      {"1", "first-order optimality at the answer: projected Lagrangian gradient, infinity norm over the scaled "
            "variables, relative to max(1, |J|)"},
      kNaN, kCaseDim},
     [](const TransitionCase& c) { return c.result.optimality; }},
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
    // No _FillValue: unwritten rows read 0, the flag not_run.
    {"status", {"1", "outcome of the transition optimisation"}, std::nullopt, kCaseDim,
     enum_names<engine::TransitionStatus>()},
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.result.status); }};

/// -1 (no message) is written for every case without one; no _FillValue.
inline constexpr Field<std::int32_t> kMessageId{
    "message_id", {"1", "index of the case's message in /messages/text, -1: none"}, std::nullopt, kCaseDim};

inline constexpr std::array<CaseVariable<std::int32_t>, 3> kCounts{{
    {{"iterations", {"1", "optimiser iterations (gradient evaluations)"}, std::nullopt, kCaseDim},
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.iterations); }},
    {{"evaluations", {"1", "simulations of the trajectory"}, std::nullopt, kCaseDim},
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.evaluations); }},
    {{"starts_tried", {"1", "starts of the multi-start search that were solved"}, std::nullopt, kCaseDim},
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.starts_tried); }},
}};

inline constexpr CaseVariable<std::int8_t> kBestStart{
    {"best_start", {"1", "which start of the multi-start search gave the answer"}, std::nullopt, kCaseDim,
     enum_names<engine::StartKind>()},
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.result.best_start); }};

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

/// The identity of each case's job: tailsweep/jobs/job_identity.hpp.
inline constexpr Field<Text> kJobId{
    "job_id", {"", "identity of the transition job of the case: 128-bit hash of its inputs, hex"}, std::nullopt,
    kCaseDim};

/// Every variable of /transitions, in the order written.
inline constexpr std::tuple kAll{&kCase,     &kDesign, &kObjective, &kActuator, &kInitial, &kTarget,
                                 &kSummary,  &kFeasible, &kTailFirst, &kStatus, &kMessageId,
                                 &kCounts,   &kBestStart, &kCost,  &kInterval,  &kElevonCommands,
                                 &kThrustCommands, &kJobId};

/// /messages: the distinct non-empty messages of the cases.
inline constexpr Field<std::int32_t> kMessage =
    coordinate<std::int32_t>("message", kMessageDim, {"1", "message index (/transitions/message_id)"});
inline constexpr Field<Text> kText{
    "text", {"", "text of a distinct message of the transition cases"}, std::nullopt, kMessageDim};

/// Every variable of /messages, in the order written.
inline constexpr std::tuple kMessages{&kMessage, &kText};

}  // namespace tailsweep::outputs::internal::transition_records
