// The record schema of /designs (private to the outputs layer): the design
// coordinate and identifier; the swept parameters follow, one [design]
// variable each, named by their symbol (kParameter describes them).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <tuple>

#include "variables.hpp"

namespace tailsweep::outputs::internal::design_records {

inline constexpr std::array<std::string_view, 1> kDesignDim{"design"};

inline constexpr Field<std::int32_t> kDesign = coordinate<std::int32_t>("design", kDesignDim, {"1", "design index"});
inline constexpr Field<std::int32_t> kDesignId{
    "design_id", {"1", "design identifier: index of the design in the sweep"}, std::nullopt, kDesignDim};
/// A swept vehicle parameter: named by its symbol, in its file units; the
/// name and units here stand for those of each parameter.
inline constexpr Field<double> kParameter{
    "{parameter}", {"{units}", "vehicle parameter {parameter} (docs/model.md section 7)"}, kNaN, kDesignDim};

/// Every variable of /designs, in the order written.
inline constexpr std::tuple kAll{&kDesign, &kDesignId, &kParameter};

}  // namespace tailsweep::outputs::internal::design_records
