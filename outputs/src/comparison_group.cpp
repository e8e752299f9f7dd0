// The /comparison group: where each trajectory runs relative to the static
// envelope of its design.
#include "comparison_group.hpp"

#include <array>
#include <string_view>

#include "variables.hpp"

namespace tailsweep::outputs::internal {
namespace {

using engine::Comparison;
template <class T>
using ComparisonVariable = Variable<T, Comparison>;

constexpr std::array<ComparisonVariable<std::uint8_t>, 2> kInside{{
    {"start_inside", {"1", "the first sample lies inside the static envelope (1)"}, std::nullopt,
     [](const Comparison& c) -> std::uint8_t { return c.start_inside ? 1 : 0; }},
    {"end_inside", {"1", "the last sample lies inside the static envelope (1)"}, std::nullopt,
     [](const Comparison& c) -> std::uint8_t { return c.end_inside ? 1 : 0; }},
}};
constexpr std::array<std::uint8_t, 2> kInsideFlagValues{0, 1};
constexpr std::string_view kInsideFlagMeanings = "outside inside";

constexpr std::array<ComparisonVariable<double>, 3> kMeasures{{
    {"outside_fraction", {"1", "share of trajectory samples outside the static envelope of the design"}, kNaN,
     [](const Comparison& c) { return c.outside_fraction; }},
    {"end_distance", {"m s-1", "airspeed distance from the last sample to the static envelope at its pitch (0: inside)"},
     kNaN, [](const Comparison& c) { return c.end_distance; }},
    {"max_distance", {"m s-1", "largest airspeed distance of a sample to the static envelope at its pitch"},
     kNaN, [](const Comparison& c) { return c.max_distance; }},
}};

}  // namespace

void write_comparison(hid_t file, const std::vector<std::optional<Comparison>>& rows) {
  Handle group = create_group(file, "comparison");
  const std::vector<std::int32_t> ids = indices(rows.size());
  Handle cases = create_coordinate<std::int32_t>(group.id(), "case", ids, {"1", "transition case index"});
  for (const auto& variable : kInside) {
    Handle v = write_row_variable(group.id(), cases.id(), variable, rows);
    set_flags<std::uint8_t>(v.id(), kInsideFlagValues, kInsideFlagMeanings);
  }
  for (const auto& variable : kMeasures) write_row_variable(group.id(), cases.id(), variable, rows);
}

}  // namespace tailsweep::outputs::internal
