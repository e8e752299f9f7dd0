// Shared pieces of the sweep file's groups (private to the outputs layer):
// Field, the description of one variable (the record tables of the
// *_records.hpp headers are made of them), Variable<T, Row>, a Field with
// the map from a row (a trim point, a transition case, a trajectory sample)
// to its element in file units, and the helpers that create CF variables
// and coordinates (dimension scales) from them.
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
  std::string_view units;      ///< UDUNITS spelling, "1" when dimensionless; empty for texts
  std::string_view long_name;
};

/// The element type of a text variable (variable-length UTF-8 strings).
struct Text {};

/// Dimension names of a variable, slowest first.
using Dims = std::span<const std::string_view>;

/// The description of one variable of the file: the single source of its
/// name, type, units, long name, fill, dimensions and flags, from which the
/// writer creates it and `schema()` lists it.
template <class T>
struct Field {
  const char* name;
  Metadata metadata;
  std::optional<T> fill;        ///< HDF5 fill and _FillValue of never-written elements;
                                ///< none where 0 is a value (HDF5's default fill, 0)
  Dims dims;
  /// CF flag_meanings of an enumeration (flag_values 0, 1, ..., n-1); empty: none.
  std::span<const std::string_view> flags = {};
  std::string_view sample_dimension = {};  ///< CF ragged-array count variables only
  bool coordinate = false;                 ///< a dimension scale (no fill, its own dimension)
};

/// A variable with one element per `Row` (a trim point, a transition case,
/// a trajectory sample): its Field and the element in file units.
template <class T, class Row>
struct Variable : Field<T> {
  T (*value)(const Row&);
};

/// A coordinate variable (dimension scale) of dimension `name`.
template <class T>
constexpr Field<T> coordinate(const char* name, Dims self, Metadata metadata) {
  return {name, metadata, std::nullopt, self, {}, {}, true};
}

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

/// Creates `field` in `group` over the dimensions of the coordinate
/// variables `scales` (one per axis, attached as dimension scales; their
/// names are field.dims): units, long_name, the fill value as HDF5 fill
/// value and `_FillValue` of the variable's type, then the CF flags and
/// sample_dimension where the field has them.
template <Numeric T>
Handle create_variable(hid_t group, const Field<T>& field, std::initializer_list<hid_t> scales,
                       const DatasetOptions& options = {}) {
  std::vector<hsize_t> dims;
  for (hid_t scale : scales) dims.push_back(dataset_dims(scale).at(0));
  Handle variable = create_dataset<T>(group, field.name, dims, field.fill, options);
  set_attribute(variable.id(), "units", field.metadata.units);
  set_attribute(variable.id(), "long_name", field.metadata.long_name);
  if (field.fill) set_attribute(variable.id(), "_FillValue", *field.fill);
  unsigned axis = 0;
  for (hid_t scale : scales) attach_dimension_scale(variable.id(), scale, axis++);
  if (!field.flags.empty()) {
    set_attribute<T>(variable.id(), "flag_values", flag_values<T>(field.flags.size()));
    set_attribute(variable.id(), "flag_meanings", joined(field.flags));
  }
  if (!field.sample_dimension.empty())
    set_attribute(variable.id(), "sample_dimension", field.sample_dimension);
  return variable;
}

/// Creates the coordinate variable (dimension scale) `field` holding
/// `values`: no _FillValue, as CF wants of coordinates.
template <Numeric T>
Handle create_coordinate(hid_t group, const Field<T>& field, std::span<const T> values,
                         const DatasetOptions& options = {}) {
  const hsize_t size = values.size();
  Handle coordinate = create_dataset<T>(group, field.name, {&size, 1}, std::nullopt, options);
  write_dataset<T>(coordinate.id(), values);
  set_attribute(coordinate.id(), "units", field.metadata.units);
  set_attribute(coordinate.id(), "long_name", field.metadata.long_name);
  set_dimension_scale(coordinate.id(), field.name);
  return coordinate;
}

/// Creates the 1-D text variable `field` (variable-length UTF-8, long_name
/// only) over the coordinate `scale`.
inline Handle create_text_variable(hid_t group, const Field<Text>& field, std::span<const std::string> texts,
                                   hid_t scale) {
  Handle text = write_string_array(group, field.name, texts);
  set_attribute(text.id(), "long_name", field.metadata.long_name);
  attach_dimension_scale(text.id(), scale, 0);
  return text;
}

/// Creates the text variable `field` over the coordinates `scales` (one
/// per axis), `texts` in C order.
inline Handle create_text_variable(hid_t group, const Field<Text>& field, std::span<const std::string> texts,
                                   std::initializer_list<hid_t> scales) {
  std::vector<hsize_t> dims;
  for (hid_t scale : scales) dims.push_back(dataset_dims(scale).at(0));
  Handle text = write_string_array(group, field.name, texts, dims);
  set_attribute(text.id(), "long_name", field.metadata.long_name);
  unsigned axis = 0;
  for (hid_t scale : scales) attach_dimension_scale(text.id(), scale, axis++);
  return text;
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
  Handle dataset = create_variable<T>(group, variable, {scale});
  write_dataset<T>(dataset.id(), values);
  return dataset;
}

}  // namespace tailsweep::outputs::internal
