// The record schema of /trajectories (private to the outputs layer): every
// variable, coordinates first, in the order written. The writer
// (trajectories.cpp) and the schema listing (schema.cpp) read it from here
// and nowhere else.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <tuple>

#include "tailsweep/engine/transition.hpp"
#include "tailsweep/model/units.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal::trajectory_records {

/// One sample of a trajectory: element `index` of each of its arrays.
struct Sample {
  const engine::Trajectory& trajectory;
  std::size_t index;
  const model::State<double>& state() const { return trajectory.state[index]; }
};

inline constexpr std::array<std::string_view, 1> kCaseDim{"case"};
inline constexpr std::array<std::string_view, 1> kObsDim{"obs"};

inline constexpr Field<std::int32_t> kCase = coordinate<std::int32_t>("case", kCaseDim, {"1", "transition case index"});
inline constexpr Field<std::int64_t> kObs = coordinate<std::int64_t>("obs", kObsDim, {"1", "index of a trajectory sample"});
/// CF contiguous ragged array: the samples of case k are the row_size[k]
/// after those of cases 0..k-1.
inline constexpr Field<std::int32_t> kRowSize{
    "row_size", {"1", "number of trajectory samples of the case"}, std::nullopt, kCaseDim, {}, "obs"};
inline constexpr Field<std::int64_t> kRowStart{
    "row_start", {"1", "index of the first sample of the case, the sum of the earlier row_size"}, std::nullopt,
    kCaseDim};

/// The [obs] variables; angles converted from rad to degree.
inline constexpr std::array<Variable<double, Sample>, 16> kSamples{{
    {{"time", {"s", "time since the start of the transition"}, kNaN, kObsDim},
     [](const Sample& s) { return s.trajectory.time[s.index]; }},
    {{"u", {"m s-1", "body-axis velocity u"}, kNaN, kObsDim}, [](const Sample& s) { return s.state()[model::kU]; }},
    {{"w", {"m s-1", "body-axis velocity w"}, kNaN, kObsDim}, [](const Sample& s) { return s.state()[model::kW]; }},
    {{"q", {"degree s-1", "pitch rate q"}, kNaN, kObsDim},
     [](const Sample& s) { return model::rad_to_deg(s.state()[model::kQ]); }},
    {{"x", {"m", "inertial position x (horizontal)"}, kNaN, kObsDim},
     [](const Sample& s) { return s.state()[model::kX]; }},
    {{"z", {"m", "inertial position z (down)"}, kNaN, kObsDim},
     [](const Sample& s) { return s.state()[model::kZ]; }},
    {{"h", {"m", "altitude h = -z"}, kNaN, kObsDim}, [](const Sample& s) { return -s.state()[model::kZ]; }},
    {{"theta", {"degree", "pitch angle theta (0: hover, -90 degree: level flight)"}, kNaN, kObsDim},
     [](const Sample& s) { return model::rad_to_deg(s.state()[model::kTheta]); }},
    {{"V", {"m s-1", "airspeed V"}, kNaN, kObsDim}, [](const Sample& s) { return s.trajectory.airspeed[s.index]; }},
    {{"alpha_in", {"degree", "angle of attack in the propeller slipstream"}, kNaN, kObsDim},
     [](const Sample& s) { return model::rad_to_deg(s.trajectory.alpha_in[s.index]); }},
    {{"alpha_out", {"degree", "free-stream angle of attack"}, kNaN, kObsDim},
     [](const Sample& s) { return model::rad_to_deg(s.trajectory.alpha_out[s.index]); }},
    {{"thrust_cmd", {"N", "commanded total thrust"}, kNaN, kObsDim},
     [](const Sample& s) { return s.trajectory.thrust_cmd[s.index]; }},
    {{"thrust", {"N", "realised (acting) total thrust"}, kNaN, kObsDim},
     [](const Sample& s) { return s.trajectory.thrust[s.index]; }},
    {{"thrust_limit", {"N", "largest thrust available at the sample"}, kNaN, kObsDim},
     [](const Sample& s) { return s.trajectory.thrust_limit[s.index]; }},
    {{"elevon_cmd", {"degree", "commanded elevon deflection"}, kNaN, kObsDim},
     [](const Sample& s) { return model::rad_to_deg(s.trajectory.elevon_cmd[s.index]); }},
    {{"elevon", {"degree", "realised elevon deflection"}, kNaN, kObsDim},
     [](const Sample& s) { return model::rad_to_deg(s.trajectory.elevon[s.index]); }},
}};

/// Every variable of /trajectories, in the order written.
inline constexpr std::tuple kAll{&kCase, &kObs, &kRowSize, &kRowStart, &kSamples};

}  // namespace tailsweep::outputs::internal::trajectory_records
