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
inline constexpr std::array<std::string_view, 1> kCaseDim{"case"};
inline constexpr std::array<std::string_view, 2> kCaseParameterDims{"case", "parameter"};
inline constexpr std::array<std::string_view, 2> kValidFlags{"invalid", "valid"};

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

/// The transition cases of /transitions, in their order.
inline constexpr Field<std::int32_t> kCase = coordinate<std::int32_t>("case", kCaseDim, {"1", "transition case index"});
inline constexpr std::array<Field<double>, 4> kCaseDerivatives{{
    {"d_objective", {"1 per parameter unit", "derivative of the optimal objective with respect to the parameter"},
     kNaN, kCaseParameterDims},
    {"d_t_final", {"s per parameter unit", "derivative of the final time t_f with respect to the parameter"}, kNaN,
     kCaseParameterDims},
    {"d_dh_final",
     {"m per parameter unit", "derivative of the altitude change h(t_f) - h(0) with respect to the parameter"},
     kNaN, kCaseParameterDims},
    {"d_dh_max_loss",
     {"m per parameter unit", "derivative of the largest altitude loss with respect to the parameter"}, kNaN,
     kCaseParameterDims},
}};
inline constexpr Field<std::uint8_t> kSensitivityValid{
    "sensitivity_valid", {"1", "the active set of the case is stable under small parameter changes (1)"},
    std::nullopt, kCaseDim, kValidFlags};

/// Every variable of /sensitivities, in the order written.
inline constexpr std::tuple kAll{&kParameter, &kParameterUnits, &kInterval, &kDIntervalLo, &kDIntervalHi,
                                 &kCase,      &kCaseDerivatives, &kSensitivityValid};

}  // namespace tailsweep::outputs::internal::sensitivity_records
