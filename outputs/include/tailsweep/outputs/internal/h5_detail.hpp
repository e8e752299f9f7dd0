// Pieces that the templates of tailsweep/outputs/h5.hpp need but users of the
// output layer must not call: the error-stack reporter behind call_checked,
// the C++-to-HDF5 type map, and the untyped cores of the typed helpers.
#pragma once

#include <hdf5.h>

#include <concepts>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace tailsweep::outputs {

/// Arithmetic types with an HDF5 native counterpart (bool has none).
template <class T>
concept Numeric = std::is_arithmetic_v<T> && !std::same_as<T, bool>;

}  // namespace tailsweep::outputs

namespace tailsweep::outputs::internal {

/// Turns off HDF5's automatic printing of errors to stderr for the calling
/// thread (HDF5 keeps one error stack per thread in thread-safe builds).
/// Cheap after the first call on a thread.
void silence_automatic_printing();

/// Throws outputs::Error for the failed call `what`, with the calling
/// thread's HDF5 error stack (outermost call first) appended; clears it.
[[noreturn]] void throw_hdf5_error(std::string_view what);

/// Whether an HDF5 C function result reports failure (negative).
template <class Result>
bool is_failure(Result result) {
  if constexpr (std::is_enum_v<Result>) {
    return is_failure(static_cast<std::underlying_type_t<Result>>(result));
  } else {
    static_assert(std::is_signed_v<Result>,
                  "call_checked needs a function that reports failure by a negative result");
    return result < 0;
  }
}

/// HDF5 native type of T; library-owned, never close it.
template <Numeric T>
hid_t native_type() {
  if constexpr (std::is_floating_point_v<T>) {
    static_assert(sizeof(T) == sizeof(float) || sizeof(T) == sizeof(double));
    if constexpr (sizeof(T) == sizeof(float)) return H5T_NATIVE_FLOAT;
    else return H5T_NATIVE_DOUBLE;
  } else if constexpr (std::is_signed_v<T>) {
    if constexpr (sizeof(T) == 1) return H5T_NATIVE_INT8;
    else if constexpr (sizeof(T) == 2) return H5T_NATIVE_INT16;
    else if constexpr (sizeof(T) == 4) return H5T_NATIVE_INT32;
    else return H5T_NATIVE_INT64;
  } else {
    if constexpr (sizeof(T) == 1) return H5T_NATIVE_UINT8;
    else if constexpr (sizeof(T) == 2) return H5T_NATIVE_UINT16;
    else if constexpr (sizeof(T) == 4) return H5T_NATIVE_UINT32;
    else return H5T_NATIVE_UINT64;
  }
}

/// Writes `count` elements of `mem_type` at `data` into the hyperslab
/// [start, start + extent) of `dataset`; an empty `start` means the whole
/// dataset. Throws std::invalid_argument when `count` does not match.
void write_selection(hid_t dataset, std::span<const hsize_t> start, std::span<const hsize_t> extent,
                     hid_t mem_type, const void* data, std::size_t count);

/// Writes attribute `name` (replacing one of that name) of `type` with
/// `dims` (empty: scalar) from `data`.
void write_attribute(hid_t object, const std::string& name, hid_t type,
                     std::span<const hsize_t> dims, const void* data);

/// Number of elements of dataset `dataset` or attribute `attribute`.
std::size_t dataset_size(hid_t dataset);
std::size_t attribute_size(hid_t object, const std::string& name);

/// Reads the whole dataset, or the attribute, converted to `mem_type`.
void read_dataset(hid_t dataset, hid_t mem_type, void* data);
void read_attribute(hid_t object, const std::string& name, hid_t mem_type, void* data);

/// Reads the dataset's HDF5 fill value converted to `mem_type`.
void read_fill_value(hid_t dataset, hid_t mem_type, void* value);

}  // namespace tailsweep::outputs::internal
