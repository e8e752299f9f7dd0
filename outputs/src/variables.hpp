// Shared pieces of the sweep file's groups (private to the outputs layer):
// CF metadata and the Variable<T, Row> tables that map a row (a trim point,
// a transition case, a trajectory sample) to one element in file units, and
// the helpers that create CF variables and coordinates (dimension scales).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tailsweep/outputs/h5.hpp"

namespace tailsweep::outputs::internal {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// CF metadata of a variable.
struct Metadata {
  std::string_view units;      ///< UDUNITS spelling, "1" when dimensionless
  std::string_view long_name;
};

/// A variable with one element per `Row` (a trim point, a transition case,
/// a trajectory sample).
template <class T, class Row>
struct Variable {
  const char* name;
  Metadata metadata;
  std::optional<T> fill;        ///< HDF5 fill and _FillValue of never-written elements;
                                ///< none where 0 is a value (HDF5's default fill, 0)
  T (*value)(const Row&);       ///< the element, in file units
};

/// Whether `name` can name an HDF5 link (and a netCDF variable).
inline bool is_valid_name(std::string_view name) {
  return !name.empty() && name != "." && name.find('/') == std::string_view::npos;
}

/// 0, 1, ..., n-1 as int32 (index coordinates).
inline std::vector<std::int32_t> indices(std::size_t n) {
  std::vector<std::int32_t> values(n);
  std::iota(values.begin(), values.end(), 0);
  return values;
}

/// Names joined by single spaces (CF flag_meanings).
template <class Range>
std::string joined(const Range& names) {
  std::string text;
  for (const auto& name : names) {
    if (!text.empty()) text += ' ';
    text += name;
  }
  return text;
}

/// 0, 1, ..., n-1 as the flag values of an enumeration of n members.
template <class T>
std::vector<T> flag_values(std::size_t n) {
  std::vector<T> values(n);
  std::iota(values.begin(), values.end(), T{0});
  return values;
}

/// Creates variable `name` in `group` over the dimensions of the coordinate
/// variables `scales` (one per axis, attached as dimension scales) with
/// `units`, `long_name` and, when `fill` is set, that fill value as HDF5 fill
/// value and as `_FillValue` of the variable's type.
template <Numeric T>
Handle create_variable(hid_t group, const std::string& name, std::initializer_list<hid_t> scales,
                       const Metadata& metadata, std::optional<T> fill,
                       const DatasetOptions& options = {}) {
  std::vector<hsize_t> dims;
  for (hid_t scale : scales) dims.push_back(dataset_dims(scale).at(0));
  Handle variable = create_dataset<T>(group, name, dims, fill, options);
  set_attribute(variable.id(), "units", metadata.units);
  set_attribute(variable.id(), "long_name", metadata.long_name);
  if (fill) set_attribute(variable.id(), "_FillValue", *fill);
  unsigned axis = 0;
  for (hid_t scale : scales) attach_dimension_scale(variable.id(), scale, axis++);
  return variable;
}

/// Creates the coordinate variable (dimension scale) `name` holding `values`:
/// no _FillValue, as CF wants of coordinates.
template <Numeric T>
Handle create_coordinate(hid_t group, const std::string& name, std::span<const T> values,
                         const Metadata& metadata, const DatasetOptions& options = {}) {
  const hsize_t size = values.size();
  Handle coordinate = create_dataset<T>(group, name, {&size, 1}, std::nullopt, options);
  write_dataset<T>(coordinate.id(), values);
  set_attribute(coordinate.id(), "units", metadata.units);
  set_attribute(coordinate.id(), "long_name", metadata.long_name);
  set_dimension_scale(coordinate.id(), name);
  return coordinate;
}

/// Sets the CF `flag_values` and `flag_meanings` (space separated) of an
/// enumeration variable.
template <Numeric T>
void set_flags(hid_t variable, std::span<const T> values, std::string_view meanings) {
  set_attribute<T>(variable, "flag_values", values);
  set_attribute(variable, "flag_meanings", meanings);
}

/// Creates the variable of `variable` over the 1-D coordinate `scale` and
/// writes it: the value of each recorded row, the fill value (or 0) where a
/// row was never submitted.
template <class T, class Row>
Handle write_row_variable(hid_t group, hid_t scale, const Variable<T, Row>& variable,
                          const std::vector<std::optional<Row>>& rows) {
  std::vector<T> values(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    values[i] = rows[i] ? variable.value(*rows[i]) : variable.fill.value_or(T{});
  Handle dataset = create_variable<T>(group, variable.name, {scale}, variable.metadata, variable.fill);
  write_dataset<T>(dataset.id(), values);
  return dataset;
}

}  // namespace tailsweep::outputs::internal
