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

/// Sobol indices over a Saltelli design (zero-length dimensions otherwise).
inline constexpr std::array<std::string_view, 1> kSobolOutputDim{"sobol_output"};
inline constexpr std::array<std::string_view, 1> kSobolParameterDim{"sobol_parameter"};
inline constexpr std::array<std::string_view, 1> kBoundDim{"bound"};
inline constexpr std::array<std::string_view, 2> kSobolDims{"sobol_output", "sobol_parameter"};
inline constexpr std::array<std::string_view, 3> kSobolCiDims{"sobol_output", "sobol_parameter", "bound"};
inline constexpr Field<Text> kSobolOutput{
    "sobol_output", {"", "result the Sobol indices apportion the variance of (docs/analysis.md, \"Sobol indices\")"},
    std::nullopt, kSobolOutputDim, {}, {}, true};
inline constexpr Field<Text> kSobolParameter{
    "sobol_parameter", {"", "sampled vehicle parameter of the Saltelli design (docs/model.md section 7)"},
    std::nullopt, kSobolParameterDim, {}, {}, true};
inline constexpr Field<Text> kBound{
    "bound", {"", "end of a confidence interval: lower, upper"}, std::nullopt, kBoundDim, {}, {}, true};
inline constexpr std::array<Field<double>, 2> kSobolIndices{{
    {"sobol_first", {"1", "first-order Sobol index (Jansen's estimator)"}, kNaN, kSobolDims},
    {"sobol_total", {"1", "total Sobol index (Jansen's estimator)"}, kNaN, kSobolDims},
}};
inline constexpr std::array<Field<double>, 2> kSobolIntervals{{
    {"sobol_first_ci", {"1", "95 % bootstrap confidence interval of sobol_first"}, kNaN, kSobolCiDims},
    {"sobol_total_ci", {"1", "95 % bootstrap confidence interval of sobol_total"}, kNaN, kSobolCiDims},
}};
inline constexpr std::array<Field<std::int64_t>, 2> kSobolCounts{{
    {"sobol_rows_used", {"1", "base rows whose k + 2 designs all have the output"}, std::nullopt, kSobolOutputDim},
    {"sobol_failed_designs",
     {"1", "designs without the output (no corridor at the pitch, transition not converged): left out"},
     std::nullopt, kSobolOutputDim},
}};

/// Grid derivatives: the static grid's coordinates again (a group's
/// dimensions are its own), the derivatives at every point.
inline constexpr std::array<std::string_view, 1> kDesignDim{"design"};
inline constexpr std::array<std::string_view, 1> kPitchDim{"pitch"};
inline constexpr std::array<std::string_view, 1> kAirspeedDim{"airspeed"};
inline constexpr std::array<std::string_view, 4> kGridParameterDims{"design", "pitch", "airspeed", "parameter"};
inline constexpr Field<std::int32_t> kDesign = coordinate<std::int32_t>("design", kDesignDim, {"1", "design index"});
inline constexpr Field<double> kPitch = coordinate<double>("pitch", kPitchDim, {"degree", "pitch angle theta"});
inline constexpr Field<double> kAirspeed = coordinate<double>("airspeed", kAirspeedDim, {"m s-1", "airspeed V"});
inline constexpr std::array<Field<double>, 3> kGridDerivatives{{
    {"d_alpha_out", {"degree per parameter unit", "derivative of /static/alpha_out at the trim"}, kNaN,
     kGridParameterDims},
    {"d_elevon", {"degree per parameter unit", "derivative of /static/elevon at the trim"}, kNaN, kGridParameterDims},
    {"d_thrust", {"N per parameter unit", "derivative of /static/thrust (total) at the trim"}, kNaN,
     kGridParameterDims},
}};

/// Whether `name` belongs to the grid derivatives (written only for a spec
/// with sensitivities.grid).
constexpr bool is_grid_field(std::string_view name) {
  if (name == kDesign.name || name == kPitch.name || name == kAirspeed.name) return true;
  for (const auto& f : kGridDerivatives)
    if (name == f.name) return true;
  return false;
}

/// Every variable of /sensitivities, in the order written.
inline constexpr std::tuple kAll{&kParameter,       &kParameterUnits, &kInterval,     &kDIntervalLo,
                                 &kDIntervalHi,     &kCase,           &kCaseDerivatives, &kSensitivityValid,
                                 &kSobolOutput,     &kSobolParameter, &kBound,        &kSobolIndices,
                                 &kSobolIntervals,  &kSobolCounts,    &kDesign,       &kPitch,
                                 &kAirspeed,        &kGridDerivatives};

}  // namespace tailsweep::outputs::internal::sensitivity_records
