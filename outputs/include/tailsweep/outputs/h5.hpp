// A small C++ layer over the HDF5 C API for the netCDF-4 shaped files of
// docs/hdf5-layout.md: one move-only Handle owning any hid_t, one checked
// call wrapper that turns an HDF5 failure into outputs::Error carrying HDF5's
// error stack as text, and the typed helpers the layout needs (groups and
// datasets tracking creation order, chunked + shuffle + deflate datasets,
// attributes, scalar strings, dimension scales, read-back for tests).
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tailsweep/outputs/internal/h5_detail.hpp"

namespace tailsweep::outputs {

/// Failure of an HDF5 call: what() names the call and its object, then lists
/// HDF5's error stack, outermost function first, one "func(): description
/// [major; minor]" per line.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Owns one HDF5 identifier of any kind (file, group, dataset, dataspace,
/// datatype, property list, attribute) and closes it with the matching
/// H5?close. Move-only; an empty Handle holds H5I_INVALID_HID.
class Handle {
 public:
  Handle() noexcept = default;
  /// Takes ownership of `id` (a valid identifier, or H5I_INVALID_HID).
  explicit Handle(hid_t id) noexcept : id_(id) {}
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  /// Closes the identifier; a failure is swallowed (destructors do not throw).
  ~Handle();

  hid_t id() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ >= 0; }

  /// Closes now and reports a failure (e.g. a failed flush in H5Fclose) as
  /// Error. No-op on an empty Handle.
  void close();

 private:
  hid_t id_ = H5I_INVALID_HID;
};

/// Calls the HDF5 C function `fn(args...)` and returns its result. A negative
/// result (how herr_t, htri_t, hid_t, hssize_t, ssize_t and enumerations
/// such as H5S_class_t report failure) throws Error whose message starts
/// with `what` (name the call and its object, e.g. "H5Gopen2 /static")
/// followed by the HDF5 error stack. Turns off HDF5's automatic error
/// printing on the calling thread.
template <class Fn, class... Args>
auto call_checked(std::string_view what, Fn fn, Args... args) {
  internal::silence_automatic_printing();
  const auto result = fn(args...);
  if (internal::is_failure(result)) internal::throw_hdf5_error(what);
  return result;
}

/// call_checked for a function that returns a new identifier: returns its owner.
template <class Fn, class... Args>
Handle make_handle(std::string_view what, Fn fn, Args... args) {
  return Handle(call_checked(what, fn, args...));
}

// ---------------------------------------------------------------- files, groups

/// Creates (truncating) the file at `path`. The root group tracks and indexes
/// link and attribute creation order (netCDF-4); objects use the HDF5 1.8
/// format so that HDF5 1.8 based readers (older netCDF-C) can open it.
Handle create_file(const std::string& path);

/// Opens the file at `path` read-only.
Handle open_file(const std::string& path);

/// Creates group `name` under `location` (a file or group) tracking and
/// indexing link and attribute creation order.
Handle create_group(hid_t location, const std::string& name);

/// Opens the existing group `name` (a path relative to `location`).
Handle open_group(hid_t location, const std::string& name);

/// Names of the links directly under `group`, in creation order.
std::vector<std::string> link_names(hid_t group);

// ---------------------------------------------------------------- datasets

/// Storage of a new dataset. Every dataset of rank >= 1 is chunked with
/// shuffle + deflate; every dataset tracks and indexes attribute creation
/// order and carries no modification times.
struct DatasetOptions {
  /// Maximum extent per axis (H5S_UNLIMITED allowed); empty: the extent,
  /// except that a zero-length axis becomes H5S_UNLIMITED so that it can be
  /// chunked.
  std::vector<hsize_t> max_dims;
  /// Chunk extents per axis; empty: chunk_dims_for.
  std::vector<hsize_t> chunk_dims;
  int deflate_level = 1;              ///< 1..4 (docs/hdf5-layout.md); 1: fastest, output is small anyway
  /// Chunk cache of the returned handle, bytes, capped at the dataset's
  /// chunks at creation; 0: HDF5's default (1 MiB).
  std::size_t chunk_cache_bytes = 0;
};

/// Chunk extents for a dataset of extent `dims`, maximum extent `max_dims`
/// (same rank) and `element_size` bytes: starting from the whole dataset (an
/// unlimited axis from 256 KiB worth of elements), axes are halved from the
/// first (slowest) one on until a chunk holds at most 256 KiB. A chunk thus
/// holds 128..256 KiB, or the whole dataset when that is smaller.
std::vector<hsize_t> chunk_dims_for(std::span<const hsize_t> dims, std::span<const hsize_t> max_dims,
                                    std::size_t element_size);

/// Creates dataset `name` under `location` with file and memory type `type`
/// and extent `dims` (empty: a scalar, stored contiguously). When `fill` is
/// not null it points to the HDF5 fill value (one element of `type`).
Handle create_dataset(hid_t location, const std::string& name, hid_t type,
                      std::span<const hsize_t> dims, const void* fill,
                      const DatasetOptions& options = {});

/// create_dataset with the native type of T and an optional fill value.
template <Numeric T>
Handle create_dataset(hid_t location, const std::string& name, std::span<const hsize_t> dims,
                      std::optional<T> fill = std::nullopt, const DatasetOptions& options = {}) {
  return create_dataset(location, name, internal::native_type<T>(), dims,
                        fill ? &*fill : nullptr, options);
}

/// Opens the existing dataset `name` (a path relative to `location`).
Handle open_dataset(hid_t location, const std::string& name);

/// Extent of `dataset` per axis (empty for a scalar).
std::vector<hsize_t> dataset_dims(hid_t dataset);

/// Writes the whole dataset (C order). Throws std::invalid_argument unless
/// `values` has one element per dataset element.
template <Numeric T>
void write_dataset(hid_t dataset, std::span<const T> values) {
  internal::write_selection(dataset, {}, {}, internal::native_type<T>(), values.data(),
                            values.size());
}

/// Writes the box of extent `extent` at `start` (C order). Throws
/// std::invalid_argument unless `values` fills the box exactly.
template <Numeric T>
void write_hyperslab(hid_t dataset, std::span<const hsize_t> start, std::span<const hsize_t> extent,
                     std::span<const T> values) {
  internal::write_selection(dataset, start, extent, internal::native_type<T>(), values.data(),
                            values.size());
}

/// Sets the extent of the chunked `dataset` to `dims` (one per axis, within
/// its maximum extent), growing or shrinking it (H5Dset_extent).
void extend_dataset(hid_t dataset, std::span<const hsize_t> dims);

/// Stores one chunk, already encoded by all of the dataset's filters, at
/// chunk `offset` (element coordinates of its first element), bypassing the
/// filter pipeline (H5Dwrite_chunk).
void write_chunk(hid_t dataset, std::span<const hsize_t> offset, std::span<const unsigned char> bytes);

/// Creates the scalar dataset `name` holding `value`; returns it (for attributes).
template <Numeric T>
Handle write_scalar_dataset(hid_t location, const std::string& name, T value) {
  Handle dataset = create_dataset<T>(location, name, {});
  write_dataset<T>(dataset.id(), std::span<const T>(&value, 1));
  return dataset;
}

/// Creates the scalar variable-length UTF-8 string dataset `name` holding
/// `text` (netCDF-4 NC_STRING; no size limit, unlike attributes).
Handle write_string_dataset(hid_t location, const std::string& name, std::string_view text);

/// Creates the 1-D variable-length UTF-8 string dataset `name` (netCDF-4
/// NC_STRING) holding `texts`, one element each; returns it (for attributes).
Handle write_string_array(hid_t location, const std::string& name, std::span<const std::string> texts);
/// As above, of extent `dims` (C order; one text per element).
Handle write_string_array(hid_t location, const std::string& name, std::span<const std::string> texts,
                          std::span<const hsize_t> dims);

// ---------------------------------------------------------------- attributes

/// Sets the text attribute `name` of `object`, replacing one of that name:
/// a scalar fixed-length UTF-8 string as netCDF-C writes NC_CHAR text (an
/// empty text is a null dataspace). Keep it below 64 KiB.
void set_attribute(hid_t object, const std::string& name, std::string_view text);

/// Sets the scalar numeric attribute `name` of `object` (native type of T).
template <Numeric T>
void set_attribute(hid_t object, const std::string& name, T value) {
  internal::write_attribute(object, name, internal::native_type<T>(), {}, &value);
}

/// Sets the 1-D numeric attribute `name` of `object` (non-empty `values`).
template <Numeric T>
void set_attribute(hid_t object, const std::string& name, std::span<const T> values) {
  const hsize_t n = values.size();
  internal::write_attribute(object, name, internal::native_type<T>(), {&n, 1}, values.data());
}

/// Whether `object` has an attribute `name`.
bool has_attribute(hid_t object, const std::string& name);

// ---------------------------------------------------------------- dimension scales

/// Makes `dataset` (1-D) the dimension scale named `dimension` (H5DSset_scale).
void set_dimension_scale(hid_t dataset, const std::string& dimension);

/// Attaches dimension scale `scale` to axis `axis` of `dataset` (H5DSattach_scale).
void attach_dimension_scale(hid_t dataset, hid_t scale, unsigned axis);

/// Whether `dataset` is a dimension scale.
bool is_dimension_scale(hid_t dataset);

/// Whether `scale` is attached to axis `axis` of `dataset`.
bool is_scale_attached(hid_t dataset, hid_t scale, unsigned axis);

// ---------------------------------------------------------------- reading back

/// The whole dataset in C order, converted to T.
template <Numeric T>
std::vector<T> read_dataset(hid_t dataset) {
  std::vector<T> values(internal::dataset_size(dataset));
  internal::read_dataset(dataset, internal::native_type<T>(), values.data());
  return values;
}

/// The HDF5 fill value of `dataset`, converted to T.
template <Numeric T>
T read_fill_value(hid_t dataset) {
  T value{};
  internal::read_fill_value(dataset, internal::native_type<T>(), &value);
  return value;
}

/// The numeric attribute `name` of `object` (all elements), converted to T.
template <Numeric T>
std::vector<T> read_attribute(hid_t object, const std::string& name) {
  std::vector<T> values(internal::attribute_size(object, name));
  internal::read_attribute(object, name, internal::native_type<T>(), values.data());
  return values;
}

/// The text of scalar string attribute `name` (fixed or variable length).
std::string read_string_attribute(hid_t object, const std::string& name);

/// The text of a scalar string dataset (fixed or variable length).
std::string read_string_dataset(hid_t dataset);

/// The texts of a 1-D variable-length string dataset (write_string_array).
/// Throws Error for any other dataset.
std::vector<std::string> read_string_array(hid_t dataset);

}  // namespace tailsweep::outputs
