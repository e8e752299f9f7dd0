// The record schema of /static (private to the outputs layer): every
// variable of the group, its coordinates first, in the order written. The
// writer (static_group.cpp) and the schema listing (schema.cpp) read it
// from here and nowhere else.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <tuple>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/units.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal::static_records {

using engine::TrimPoint;

/// A [design, pitch, airspeed] variable: one element per trim point.
template <class T>
using GridVariable = Variable<T, TrimPoint>;

inline constexpr std::array<std::string_view, 1> kDesignDim{"design"};
inline constexpr std::array<std::string_view, 1> kPitchDim{"pitch"};
inline constexpr std::array<std::string_view, 1> kAirspeedDim{"airspeed"};
inline constexpr std::array<std::string_view, 1> kBoundaryPointDim{"boundary_point"};
inline constexpr std::array<std::string_view, 3> kGridDims{"design", "pitch", "airspeed"};
inline constexpr std::array<std::string_view, 2> kRowDims{"design", "pitch"};
inline constexpr std::array<std::string_view, 2> kTrimmedFlags{"not_trimmed", "trimmed"};

inline constexpr Field<std::int32_t> kDesign = coordinate<std::int32_t>("design", kDesignDim, {"1", "design index"});
inline constexpr Field<double> kPitch = coordinate<double>(
    "pitch", kPitchDim, {"degree", "pitch angle theta (0: hover, -90 degree: level flight)"});
inline constexpr Field<double> kAirspeed = coordinate<double>("airspeed", kAirspeedDim, {"m s-1", "airspeed V"});

inline constexpr GridVariable<std::uint8_t> kTrimmed{
    {"trimmed", {"1", "trim found (1) or not (0)"}, std::nullopt, kGridDims, kTrimmedFlags},
    [](const TrimPoint& p) -> std::uint8_t { return p.status == engine::TrimStatus::kTrimmed ? 1 : 0; }};

inline constexpr GridVariable<std::int8_t> kStatus{
    {"status", {"1", "outcome of the trim"}, 0, kGridDims, enum_names<engine::TrimStatus>()},
    [](const TrimPoint& p) { return static_cast<std::int8_t>(p.status); }};

/// The floating-point grid variables; angles converted from rad to degree.
inline constexpr std::array<GridVariable<double>, 6> kFloatGrid{{
    {{"alpha_out", {"degree", "free-stream angle of attack"}, kNaN, kGridDims},
     [](const TrimPoint& p) { return model::rad_to_deg(p.alpha_out); }},
    {{"alpha_in", {"degree", "angle of attack in the propeller slipstream"}, kNaN, kGridDims},
     [](const TrimPoint& p) { return model::rad_to_deg(p.alpha_in); }},
    {{"elevon", {"degree", "elevon deflection"}, kNaN, kGridDims},
     [](const TrimPoint& p) { return model::rad_to_deg(p.elevon); }},
    {{"thrust", {"N", "total thrust of both propellers"}, kNaN, kGridDims},
     [](const TrimPoint& p) { return p.thrust; }},
    {{"flight_path", {"degree", "flight-path angle gamma = theta + 90 degree - alpha_out"}, kNaN, kGridDims},
     [](const TrimPoint& p) { return model::rad_to_deg(p.flight_path); }},
    {{"residual", {"N2", "trim residual J = |R|^2 at the stored point"}, kNaN, kGridDims},
     [](const TrimPoint& p) { return p.residual; }},
}};

inline constexpr GridVariable<std::int32_t> kIterations{
    {"iterations", {"1", "damped-Newton iterations, summed over all starts"}, std::nullopt, kGridDims},
    [](const TrimPoint& p) { return p.iterations; }};

/// The envelope of each pitch row (engine::Envelope, file units).
inline constexpr Field<double> kVMin{
    "v_min", {"m s-1", "lowest trimmable airspeed of the pitch row"}, kNaN, kRowDims};
inline constexpr Field<double> kVMax{
    "v_max", {"m s-1", "highest trimmable airspeed of the pitch row"}, kNaN, kRowDims};
/// A count: 0 is a value, not missing, so no _FillValue.
inline constexpr Field<std::int32_t> kIntervals{
    "intervals", {"1", "number of trimmable airspeed intervals of the pitch row"}, std::nullopt, kRowDims};

/// The corridor polylines, a CF contiguous ragged array: the boundary of
/// design d is the boundary_row_size[d] points after those of designs 0..d-1.
inline constexpr Field<std::int32_t> kBoundaryRowSize{
    "boundary_row_size", {"1", "number of boundary points of the design"}, std::nullopt, kDesignDim, {},
    "boundary_point"};
inline constexpr Field<std::int32_t> kBoundaryPoint =
    coordinate<std::int32_t>("boundary_point", kBoundaryPointDim, {"1", "index of a boundary point"});
inline constexpr Field<double> kBoundaryPitch{
    "boundary_pitch", {"degree", "pitch of the envelope boundary, a closed polyline per design"}, kNaN,
    kBoundaryPointDim};
inline constexpr Field<double> kBoundaryAirspeed{
    "boundary_airspeed", {"m s-1", "airspeed of the envelope boundary, a closed polyline per design"}, kNaN,
    kBoundaryPointDim};

/// Every variable of /static, in the order written.
inline constexpr std::tuple kAll{&kDesign,    &kPitch, &kAirspeed,  &kTrimmed, &kStatus,
                                 &kFloatGrid, &kIterations, &kVMin, &kVMax,    &kIntervals,
                                 &kBoundaryRowSize, &kBoundaryPoint, &kBoundaryPitch, &kBoundaryAirspeed};

}  // namespace tailsweep::outputs::internal::static_records
