// The schema listing (schema.hpp), made from the record tables of the
// *_records.hpp headers that the writer uses.
#include "tailsweep/outputs/schema.hpp"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <tuple>

#include <nlohmann/json.hpp>

#include "comparison_records.hpp"
#include "design_records.hpp"
#include "sensitivity_records.hpp"
#include "static_records.hpp"
#include "trajectory_records.hpp"
#include "transition_records.hpp"

namespace tailsweep::outputs {
namespace {

using internal::Field;
using internal::Text;

template <class T>
constexpr ValueType value_type() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return ValueType::kUint8;
  else if constexpr (std::is_same_v<T, std::int8_t>) return ValueType::kInt8;
  else if constexpr (std::is_same_v<T, std::int32_t>) return ValueType::kInt32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return ValueType::kInt64;
  else if constexpr (std::is_same_v<T, double>) return ValueType::kFloat64;
  else {
    static_assert(std::is_same_v<T, Text>, "a Field of an unlisted element type");
    return ValueType::kText;
  }
}

template <class T>
VariableSchema describe(std::string_view group, const Field<T>& f) {
  std::optional<double> fill;
  if constexpr (!std::is_same_v<T, Text>)
    if (f.fill) fill = static_cast<double>(*f.fill);
  const bool grid = (group == "static" && std::ranges::equal(f.dims, internal::static_records::kGridDims)) ||
                    (group == "sensitivities" && internal::sensitivity_records::is_grid_field(f.name));
  return {group, f.name, value_type<T>(), f.metadata.units, f.metadata.long_name, f.dims, f.flags, fill,
          f.sample_dimension, f.coordinate, grid};
}

/// Appends the entries of a group table: pointers to Fields (or to
/// Variables, which are Fields) and to arrays of them.
template <class Table>
void add_group(std::vector<VariableSchema>& out, std::string_view group, const Table& table) {
  std::apply(
      [&](const auto*... entries) {
        const auto add = [&](const auto* entry) {
          if constexpr (requires { entry->size(); })
            for (const auto& f : *entry) out.push_back(describe(group, f));
          else
            out.push_back(describe(group, *entry));
        };
        (add(entries), ...);
      },
      table);
}

std::vector<VariableSchema> build() {
  std::vector<VariableSchema> out;
  add_group(out, "designs", internal::design_records::kAll);
  add_group(out, "static", internal::static_records::kAll);
  add_group(out, "transitions", internal::transition_records::kAll);
  add_group(out, "trajectories", internal::trajectory_records::kAll);
  add_group(out, "messages", internal::transition_records::kMessages);
  add_group(out, "comparison", internal::comparison_records::kAll);
  add_group(out, "sensitivities", internal::sensitivity_records::kAll);
  return out;
}

}  // namespace

std::size_t value_size(ValueType t) {
  constexpr std::array<std::size_t, enum_count<ValueType>> kSizes{1, 1, 4, 8, 8, 0};
  return kSizes[static_cast<std::size_t>(t)];
}

std::span<const VariableSchema> schema() {
  static const std::vector<VariableSchema> all = build();
  return all;
}

std::vector<VariableSchema> group_schema(std::string_view group) {
  std::vector<VariableSchema> out;
  for (const VariableSchema& v : schema())
    if (v.group == group) out.push_back(v);
  return out;
}

std::size_t bytes_per_element(std::string_view group, std::span<const std::string_view> dims) {
  std::size_t bytes = 0;
  for (const VariableSchema& v : schema())
    if (v.group == group && std::ranges::equal(v.dims, dims)) bytes += value_size(v.type);
  return bytes;
}

std::string schema_json() {
  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  for (const VariableSchema& v : schema()) {
    if (groups.empty() || groups.back()["name"] != v.group)
      groups.push_back({{"name", v.group}, {"variables", nlohmann::ordered_json::array()}});
    nlohmann::ordered_json j;
    j["name"] = v.name;
    j["type"] = to_string(v.type);
    j["units"] = v.units;
    j["long_name"] = v.long_name;
    j["dims"] = std::vector<std::string_view>(v.dims.begin(), v.dims.end());
    if (!v.fill) j["fill"] = nullptr;
    else if (std::isnan(*v.fill)) j["fill"] = "NaN";
    else j["fill"] = *v.fill;
    j["flag_meanings"] = std::vector<std::string_view>(v.flags.begin(), v.flags.end());
    j["sample_dimension"] = v.sample_dimension;
    j["coordinate"] = v.coordinate;
    j["grid"] = v.grid;
    groups.back()["variables"].push_back(std::move(j));
  }
  nlohmann::ordered_json out;
  out["format_version"] = kFormatVersion;
  out["groups"] = std::move(groups);
  return out.dump(1);
}

}  // namespace tailsweep::outputs
