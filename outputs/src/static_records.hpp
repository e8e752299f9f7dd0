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
inline constexpr std::array<std::string_view, 1> kIntervalDim{"interval"};
inline constexpr std::array<std::string_view, 1> kBoundaryRingDim{"boundary_ring"};
inline constexpr std::array<std::string_view, 2> kRingFlags{"outer", "hole"};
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
    // No _FillValue: unwritten elements read as HDF5's fill 0, the flag
    // not_run, and a _FillValue would collide with that flag (and make
    // xarray decode the int8 flags to float).
    {"status", {"1", "outcome of the trim"}, std::nullopt, kGridDims, enum_names<engine::TrimStatus>()},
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
    {{"residual", {"N2", "trim residual J = |R|^2 at the stored trim; where none, the smallest J found"}, kNaN,
      kGridDims},
     [](const TrimPoint& p) { return p.residual; }},
}};

inline constexpr GridVariable<std::int32_t> kIterations{
    {"iterations", {"1", "damped-Newton iterations, summed over all starts"}, std::nullopt, kGridDims},
    [](const TrimPoint& p) { return p.iterations; }};

inline constexpr GridVariable<std::int32_t> kRoots{
    {"roots", {"1", "number of distinct trims of the point (the stored one: smallest |alpha_out|)"}, std::nullopt,
     kGridDims},
    [](const TrimPoint& p) { return p.roots; }};

/// The envelope of each pitch row (engine::Envelope, file units).
inline constexpr Field<double> kVMin{
    "v_min", {"m s-1", "lowest trimmable airspeed of the pitch row"}, kNaN, kRowDims};
inline constexpr Field<double> kVMax{
    "v_max", {"m s-1", "highest trimmable airspeed of the pitch row"}, kNaN, kRowDims};
/// A count: 0 is a value, not missing, so no _FillValue. It counts the
/// intervals of the contiguous ragged interval_lo, interval_hi: those of
/// (design d, pitch row p) follow those of the rows before it, row-major.
inline constexpr Field<std::int32_t> kIntervals{
    "intervals", {"1", "number of trimmable airspeed intervals of the pitch row"}, std::nullopt, kRowDims};
inline constexpr Field<std::int32_t> kInterval =
    coordinate<std::int32_t>("interval", kIntervalDim, {"1", "index of a trimmable airspeed interval"});
inline constexpr Field<double> kIntervalLo{
    "interval_lo", {"m s-1", "lowest airspeed of a trimmable interval of a pitch row"}, kNaN, kIntervalDim};
inline constexpr Field<double> kIntervalHi{
    "interval_hi", {"m s-1", "highest airspeed of a trimmable interval of a pitch row"}, kNaN, kIntervalDim};

/// The corridor boundary, a contiguous ragged layout: the boundary of
/// design d is the boundary_row_size[d] points after those of designs
/// 0..d-1, made of closed rings (boundary_ring_size points each). Neither
/// this nor the intervals are declared CF ragged arrays (sample_dimension):
/// that is a discrete sampling geometry, which needs a featureType of its
/// own, and a file has one (its trajectories).
inline constexpr Field<std::int32_t> kBoundaryRowSize{
    "boundary_row_size",
    {"1", "number of boundary points of the design; design d's follow those of designs 0..d-1"},
    std::nullopt,
    kDesignDim};
inline constexpr Field<std::int32_t> kBoundaryPoint =
    coordinate<std::int32_t>("boundary_point", kBoundaryPointDim, {"1", "index of a boundary point"});
inline constexpr Field<double> kBoundaryPitch{
    "boundary_pitch", {"degree", "pitch of the envelope boundary, closed rings per design"}, kNaN,
    kBoundaryPointDim};
inline constexpr Field<double> kBoundaryAirspeed{
    "boundary_airspeed", {"m s-1", "airspeed of the envelope boundary, closed rings per design"}, kNaN,
    kBoundaryPointDim};
inline constexpr Field<std::int32_t> kBoundaryRing =
    coordinate<std::int32_t>("boundary_ring", kBoundaryRingDim, {"1", "index of a closed boundary ring"});
inline constexpr Field<std::int32_t> kBoundaryRingSize{
    "boundary_ring_size", {"1", "points of the ring, the closing point included"}, std::nullopt, kBoundaryRingDim};
inline constexpr Field<std::int32_t> kBoundaryRingDesign{
    "boundary_ring_design", {"1", "design whose boundary the ring belongs to"}, std::nullopt, kBoundaryRingDim};
inline constexpr Field<std::uint8_t> kBoundaryRingHole{
    "boundary_ring_hole", {"1", "the ring bounds an untrimmable hole of its region (1)"}, std::nullopt,
    kBoundaryRingDim, kRingFlags};

/// The identity of each static job (the column of a design and airspeed,
/// every pitch of it): tailsweep/jobs/job_identity.hpp.
inline constexpr std::array<std::string_view, 2> kColumnDims{"design", "airspeed"};
inline constexpr Field<Text> kJobId{
    "job_id", {"", "identity of the static job of the column: 128-bit hash of its inputs, hex"}, std::nullopt,
    kColumnDims};

/// Every variable of /static, in the order written.
inline constexpr std::tuple kAll{&kDesign,         &kPitch,          &kAirspeed,      &kTrimmed,
                                 &kStatus,         &kFloatGrid,      &kIterations,    &kRoots,
                                 &kVMin,           &kVMax,           &kIntervals,     &kInterval,
                                 &kIntervalLo,     &kIntervalHi,     &kBoundaryRowSize, &kBoundaryPoint,
                                 &kBoundaryPitch,  &kBoundaryAirspeed, &kBoundaryRing, &kBoundaryRingSize,
                                 &kBoundaryRingDesign, &kBoundaryRingHole, &kJobId};

}  // namespace tailsweep::outputs::internal::static_records
