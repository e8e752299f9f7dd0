// The record schema of /comparison (private to the outputs layer): every
// variable, the coordinate first, in the order written. The writer
// (comparison_group.cpp) and the schema listing (schema.cpp) read it from
// here and nowhere else.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <tuple>

#include "tailsweep/engine/comparison.hpp"
#include "tailsweep/model/units.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal::comparison_records {

using engine::Comparison;
template <class T>
using ComparisonVariable = Variable<T, Comparison>;

inline constexpr std::array<std::string_view, 1> kCaseDim{"case"};
inline constexpr std::array<std::string_view, 2> kInsideFlags{"outside", "inside"};

inline constexpr Field<std::int32_t> kCase = coordinate<std::int32_t>("case", kCaseDim, {"1", "transition case index"});

inline constexpr std::array<ComparisonVariable<std::uint8_t>, 2> kInside{{
    {{"start_inside", {"1", "the first sample lies inside the static envelope (1)"}, std::nullopt, kCaseDim,
      kInsideFlags},
     [](const Comparison& c) -> std::uint8_t { return c.start_inside ? 1 : 0; }},
    {{"end_inside", {"1", "the last sample lies inside the static envelope (1)"}, std::nullopt, kCaseDim,
      kInsideFlags},
     [](const Comparison& c) -> std::uint8_t { return c.end_inside ? 1 : 0; }},
}};

inline constexpr std::array<ComparisonVariable<double>, 2> kMeasures{{
    {{"outside_fraction", {"1", "share of trajectory samples outside the static envelope of the design"}, kNaN,
      kCaseDim},
     [](const Comparison& c) { return c.outside_fraction; }},
    {{"max_excursion",
      {"degree", "largest pitch distance from a sample outside to the nearest trimmable pitch at its airspeed"},
      kNaN, kCaseDim},
     [](const Comparison& c) { return model::rad_to_deg(c.max_excursion); }},
}};

/// Every variable of /comparison, in the order written.
inline constexpr std::tuple kAll{&kCase, &kInside, &kMeasures};

}  // namespace tailsweep::outputs::internal::comparison_records
