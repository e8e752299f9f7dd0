// The record schema of /sensitivities (private to the outputs layer): every
// variable of the group, its coordinates first, in the order written. The
// writer (sensitivity_group.cpp) and the schema listing (schema.cpp) read it
// from here and nowhere else.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <tuple>

#include "variables.hpp"

namespace tailsweep::outputs::internal::sensitivity_records {

inline constexpr std::array<std::string_view, 1> kParameterDim{"parameter"};
inline constexpr std::array<std::string_view, 1> kIntervalDim{"interval"};
inline constexpr std::array<std::string_view, 2> kIntervalParameterDims{"interval", "parameter"};

/// The parameter symbols (docs/model.md section 7), the last dimension of
/// every derivative: a text coordinate.
inline constexpr Field<Text> kParameter{
    "parameter", {"", "vehicle parameter the derivative is taken with respect to (docs/model.md section 7)"},
    std::nullopt, kParameterDim, {}, {}, true};
inline constexpr Field<Text> kParameterUnits{
    "parameter_units", {"", "file units of the parameter; each derivative is per one of them"}, std::nullopt,
    kParameterDim};
/// The intervals of /static/interval_lo, interval_hi, in their order.
inline constexpr Field<std::int32_t> kInterval =
    coordinate<std::int32_t>("interval", kIntervalDim, {"1", "index of a trimmable airspeed interval of /static"});
inline constexpr Field<double> kDIntervalLo{
    "d_interval_lo",
    {"m s-1 per parameter unit",
     "derivative of /static/interval_lo with respect to the parameter (NaN: clipped to the airspeed axis)"},
    kNaN, kIntervalParameterDims};
inline constexpr Field<double> kDIntervalHi{
    "d_interval_hi",
    {"m s-1 per parameter unit",
     "derivative of /static/interval_hi with respect to the parameter (NaN: clipped to the airspeed axis)"},
    kNaN, kIntervalParameterDims};

/// Every variable of /sensitivities, in the order written.
inline constexpr std::tuple kAll{&kParameter, &kParameterUnits, &kInterval, &kDIntervalLo, &kDIntervalHi};

}  // namespace tailsweep::outputs::internal::sensitivity_records
