// The record schema of the sweep file (docs/hdf5-layout.md): every variable
// of every result group with its type, units, long name, dimensions, fill
// and flags, as the writer creates it (it is listed from the writer's own
// tables). `tailsweep schema` prints it; the output-size estimate, `tailsweep
// info`, the Python layout tests and the docs check read it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tailsweep/model/enum_names.hpp"

namespace tailsweep::outputs {

/// Element type of a variable.
enum class ValueType : std::uint8_t { kUint8 = 0, kInt8 = 1, kInt32 = 2, kInt64 = 3, kFloat64 = 4, kText = 5 };

}  // namespace tailsweep::outputs

template <>
struct tailsweep::EnumNames<tailsweep::outputs::ValueType> {
  static constexpr std::array<std::string_view, 6> names{"uint8", "int8", "int32", "int64", "float64", "text"};
};

namespace tailsweep::outputs {

/// Bytes of one element (0 for texts, whose size varies).
std::size_t value_size(ValueType t);

/// One variable of the file.
struct VariableSchema {
  std::string_view group;        ///< "static", "transitions", ...
  std::string_view name;         ///< "{parameter}" for the swept parameters of /designs
  ValueType type;
  std::string_view units;        ///< UDUNITS; empty for texts
  std::string_view long_name;
  std::span<const std::string_view> dims;   ///< dimension names, slowest first
  std::span<const std::string_view> flags;  ///< flag_meanings (flag_values 0..n-1); empty: none
  std::optional<double> fill;    ///< _FillValue; none where 0 is a value
  std::string_view sample_dimension;  ///< CF ragged-array count variables only
  bool coordinate;               ///< a dimension scale
  /// A [design, pitch, airspeed] variable of /static: absent from the files
  /// of boundary-only runs (/static :static_output "boundary").
  bool grid;
};

/// Every variable of the result groups /designs, /static, /transitions,
/// /messages, /trajectories and /comparison, group by group in the order
/// the writer creates them.
std::span<const VariableSchema> schema();

/// The variables of `group`.
std::vector<VariableSchema> group_schema(std::string_view group);

/// Bytes of one element of each variable of `group` whose dimensions are
/// exactly `dims` (the uncompressed bytes per trim point, per trajectory
/// sample, per case, ...).
std::size_t bytes_per_element(std::string_view group, std::span<const std::string_view> dims);

/// The schema as JSON: {"format_version", "groups": [{"name", "variables":
/// [{"name", "type", "units", "long_name", "dims", "fill", "flag_meanings",
/// "sample_dimension", "coordinate"}]}]}; fill is a number, "NaN" or null.
std::string schema_json();

/// The file format version written to the root attribute format_version.
inline constexpr std::string_view kFormatVersion = "1.0";

}  // namespace tailsweep::outputs
