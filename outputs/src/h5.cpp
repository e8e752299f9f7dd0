// Implementation of the HDF5 C API layer of tailsweep/outputs/h5.hpp.
#include "tailsweep/outputs/h5.hpp"

#include <hdf5_hl.h>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <functional>
#include <memory>
#include <numeric>
#include <utility>

namespace tailsweep::outputs {
namespace {

/// Link and attribute creation order, tracked and indexed (netCDF-4 needs it).
constexpr unsigned kCreationOrder = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;

/// Upper bound of a chunk (docs/hdf5-layout.md allows 10 KiB..1 MiB).
constexpr std::size_t kChunkTargetBytes = 256 * 1024;

/// Appends one error-stack frame as "\n  func(): description [major; minor]".
herr_t append_frame(unsigned /*depth*/, const H5E_error2_t* frame, void* text_ptr) {
  auto& text = *static_cast<std::string*>(text_ptr);
  char major[128] = "";
  char minor[128] = "";
  H5Eget_msg(frame->maj_num, nullptr, major, sizeof major);
  H5Eget_msg(frame->min_num, nullptr, minor, sizeof minor);
  text += "\n  ";
  text += frame->func_name ? frame->func_name : "?";
  text += "(): ";
  text += frame->desc ? frame->desc : "";
  text += " [";
  text += major;
  text += "; ";
  text += minor;
  text += "]";
  return 0;
}

/// Closes `id` with the close function of its kind.
herr_t close_identifier(hid_t id) {
  switch (H5Iget_type(id)) {
    case H5I_FILE: return H5Fclose(id);
    case H5I_GROUP: return H5Gclose(id);
    case H5I_DATASET: return H5Dclose(id);
    case H5I_DATASPACE: return H5Sclose(id);
    case H5I_DATATYPE: return H5Tclose(id);
    case H5I_ATTR: return H5Aclose(id);
    case H5I_GENPROP_LST: return H5Pclose(id);
    case H5I_ERROR_STACK: return H5Eclose_stack(id);
    default: return H5Idec_ref(id) < 0 ? -1 : 0;
  }
}

/// Size of `type` in bytes (H5Tget_size reports failure by 0).
std::size_t type_size(hid_t type) {
  const std::size_t size = H5Tget_size(type);
  if (size == 0) internal::throw_hdf5_error("H5Tget_size");
  return size;
}

/// Path of an object for messages ("" when it has none).
std::string object_name(hid_t object) {
  std::string name(256, '\0');
  const ssize_t length = H5Iget_name(object, name.data(), name.size());
  name.resize(static_cast<std::size_t>(std::clamp<ssize_t>(length, 0, 255)));
  return name;
}

/// Dataspace of `dims` (empty: scalar) with maximum extent `max_dims`.
Handle create_space(std::span<const hsize_t> dims, std::span<const hsize_t> max_dims = {}) {
  if (dims.empty()) return make_handle("H5Screate(scalar)", H5Screate, H5S_SCALAR);
  return make_handle("H5Screate_simple", H5Screate_simple, static_cast<int>(dims.size()),
                     dims.data(), max_dims.empty() ? nullptr : max_dims.data());
}

std::size_t space_size(hid_t space) {
  return static_cast<std::size_t>(
      call_checked("H5Sget_simple_extent_npoints", H5Sget_simple_extent_npoints, space));
}

bool is_prime(std::size_t n) {
  if (n < 2) return false;
  for (std::size_t d = 2; d * d <= n; ++d) {
    if (n % d == 0) return false;
  }
  return true;
}

/// Dataset access list whose chunk cache holds `cache_bytes` but no more than
/// the `n_chunks` chunks of `chunk_bytes` the dataset has, with about 100
/// hash slots per cached chunk, a prime count (H5Pset_chunk_cache advice).
Handle chunk_cache_plist(std::size_t cache_bytes, std::size_t chunk_bytes, std::size_t n_chunks) {
  Handle dapl = make_handle("H5Pcreate(dataset access)", H5Pcreate, H5P_DATASET_ACCESS);
  const std::size_t cached_chunks = std::clamp<std::size_t>(cache_bytes / chunk_bytes, 1, n_chunks);
  cache_bytes = cached_chunks * chunk_bytes;
  std::size_t slots = std::max<std::size_t>(521, 100 * cached_chunks);
  while (!is_prime(slots)) ++slots;
  call_checked("H5Pset_chunk_cache", H5Pset_chunk_cache, dapl.id(), slots, cache_bytes,
               H5D_CHUNK_CACHE_W0_DEFAULT);
  return dapl;
}

/// Creates attribute `name` of `object` (deleting one of that name first) and
/// writes `data` to it unless null (a null dataspace has nothing to write).
void replace_attribute(hid_t object, const std::string& name, hid_t type, hid_t space,
                       const void* data) {
  if (has_attribute(object, name)) call_checked("H5Adelete " + name, H5Adelete, object, name.c_str());
  Handle attribute = make_handle("H5Acreate2 " + name, H5Acreate2, object, name.c_str(), type,
                                 space, H5P_DEFAULT, H5P_DEFAULT);
  if (data) call_checked("H5Awrite " + name, H5Awrite, attribute.id(), type, data);
}

/// Variable-length UTF-8 string type (netCDF-4 NC_STRING).
Handle vlen_string_type() {
  Handle type = make_handle("H5Tcopy(H5T_C_S1)", H5Tcopy, H5T_C_S1);
  call_checked("H5Tset_size(variable)", H5Tset_size, type.id(), H5T_VARIABLE);
  call_checked("H5Tset_cset", H5Tset_cset, type.id(), H5T_CSET_UTF8);
  return type;
}

/// Reads a scalar string stored with file type `file_type` and dataspace
/// `space` through `read(mem_type, buffer)` (H5Aread or H5Dread).
std::string read_string(hid_t file_type, hid_t space,
                        const std::function<void(hid_t, void*)>& read) {
  if (call_checked("H5Sget_simple_extent_type", H5Sget_simple_extent_type, space) == H5S_NULL) {
    return {};
  }
  if (call_checked("H5Tis_variable_str", H5Tis_variable_str, file_type) > 0) {
    Handle mem_type = vlen_string_type();
    char* text = nullptr;
    read(mem_type.id(), &text);
    const std::unique_ptr<char, herr_t (*)(void*)> owner(text, H5free_memory);
    return text ? std::string(text) : std::string();
  }
  Handle mem_type = make_handle("H5Tcopy(string)", H5Tcopy, file_type);
  const std::size_t size = type_size(file_type);
  std::string text(size, '\0');
  read(mem_type.id(), text.data());
  text.resize(std::strlen(text.c_str()));  // drop null padding
  return text;
}

/// Transfer properties of every write: a 64 KiB type-conversion buffer
/// instead of HDF5's 1 MiB, which is zeroed on every converting write
/// (strings) and costs more than the conversion itself.
Handle write_transfer_plist() {
  constexpr std::size_t kConversionBuffer = 64u * 1024;
  Handle dxpl = make_handle("H5Pcreate(dataset transfer)", H5Pcreate, H5P_DATASET_XFER);
  call_checked("H5Pset_buffer", H5Pset_buffer, dxpl.id(), kConversionBuffer, nullptr, nullptr);
  return dxpl;
}

}  // namespace

// ---------------------------------------------------------------- internal

namespace internal {

void silence_automatic_printing() {
  thread_local const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

void throw_hdf5_error(std::string_view what) {
  std::string message(what);
  message += " failed";
  const hid_t stack = H5Eget_current_stack();  // copies and clears this thread's stack
  std::string frames;
  if (stack >= 0) {
    H5Ewalk2(stack, H5E_WALK_DOWNWARD, append_frame, &frames);
    H5Eclose_stack(stack);
  }
  // A full disk is the user's to fix: one line, not HDF5's stack.
  if (frames.find("No space left on device") != std::string::npos) throw Error(message + ": no space left on device");
  message += frames.empty() ? std::string(" (HDF5 reported no error stack)")
                            : ": HDF5 error stack:" + frames;
  throw Error(message);
}

void write_selection(hid_t dataset, std::span<const hsize_t> start, std::span<const hsize_t> extent,
                     hid_t mem_type, const void* data, std::size_t count) {
  const std::string what = "H5Dwrite " + object_name(dataset);
  Handle file_space = make_handle(what, H5Dget_space, dataset);
  if (!start.empty()) {
    call_checked("H5Sselect_hyperslab", H5Sselect_hyperslab, file_space.id(), H5S_SELECT_SET,
                 start.data(), nullptr, extent.data(), nullptr);
  }
  const auto selected = static_cast<std::size_t>(
      call_checked("H5Sget_select_npoints", H5Sget_select_npoints, file_space.id()));
  if (selected != count) {
    throw std::invalid_argument(what + ": " + std::to_string(count) + " values for " +
                                std::to_string(selected) + " selected elements");
  }
  if (count == 0) return;
  const hsize_t n = count;
  Handle mem_space = create_space({&n, 1});
  const Handle dxpl = write_transfer_plist();
  call_checked(what, H5Dwrite, dataset, mem_type, mem_space.id(), file_space.id(), dxpl.id(),
               data);
}

void write_attribute(hid_t object, const std::string& name, hid_t type,
                     std::span<const hsize_t> dims, const void* data) {
  Handle space = create_space(dims);
  replace_attribute(object, name, type, space.id(), data);
}

std::size_t dataset_size(hid_t dataset) {
  Handle space = make_handle("H5Dget_space", H5Dget_space, dataset);
  return space_size(space.id());
}

std::size_t attribute_size(hid_t object, const std::string& name) {
  Handle attribute = make_handle("H5Aopen " + name, H5Aopen, object, name.c_str(), H5P_DEFAULT);
  Handle space = make_handle("H5Aget_space " + name, H5Aget_space, attribute.id());
  return space_size(space.id());
}

void read_dataset(hid_t dataset, hid_t mem_type, void* data) {
  if (dataset_size(dataset) == 0) return;
  call_checked("H5Dread", H5Dread, dataset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
}

void read_attribute(hid_t object, const std::string& name, hid_t mem_type, void* data) {
  Handle attribute = make_handle("H5Aopen " + name, H5Aopen, object, name.c_str(), H5P_DEFAULT);
  call_checked("H5Aread " + name, H5Aread, attribute.id(), mem_type, data);
}

void read_fill_value(hid_t dataset, hid_t mem_type, void* value) {
  Handle dcpl = make_handle("H5Dget_create_plist", H5Dget_create_plist, dataset);
  call_checked("H5Pget_fill_value", H5Pget_fill_value, dcpl.id(), mem_type, value);
}

}  // namespace internal

// ---------------------------------------------------------------- Handle

Handle::Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    Handle old(std::exchange(id_, std::exchange(other.id_, H5I_INVALID_HID)));
  }
  return *this;
}

Handle::~Handle() {
  if (id_ < 0) return;
  internal::silence_automatic_printing();
  if (close_identifier(id_) < 0) H5Eclear2(H5E_DEFAULT);
}

void Handle::close() {
  if (id_ < 0) return;
  call_checked("closing an HDF5 object", close_identifier, std::exchange(id_, H5I_INVALID_HID));
}

// ---------------------------------------------------------------- files, groups

Handle create_file(const std::string& path) {
  Handle fcpl = make_handle("H5Pcreate(file create)", H5Pcreate, H5P_FILE_CREATE);
  call_checked("H5Pset_link_creation_order", H5Pset_link_creation_order, fcpl.id(), kCreationOrder);
  call_checked("H5Pset_attr_creation_order", H5Pset_attr_creation_order, fcpl.id(), kCreationOrder);
  Handle fapl = make_handle("H5Pcreate(file access)", H5Pcreate, H5P_FILE_ACCESS);
  call_checked("H5Pset_libver_bounds", H5Pset_libver_bounds, fapl.id(), H5F_LIBVER_V18,
               H5F_LIBVER_V18);
  return make_handle("H5Fcreate " + path, H5Fcreate, path.c_str(), H5F_ACC_TRUNC, fcpl.id(),
                     fapl.id());
}

Handle open_file(const std::string& path) {
  return make_handle("H5Fopen " + path, H5Fopen, path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
}

Handle create_group(hid_t location, const std::string& name) {
  Handle gcpl = make_handle("H5Pcreate(group create)", H5Pcreate, H5P_GROUP_CREATE);
  call_checked("H5Pset_link_creation_order", H5Pset_link_creation_order, gcpl.id(), kCreationOrder);
  call_checked("H5Pset_attr_creation_order", H5Pset_attr_creation_order, gcpl.id(), kCreationOrder);
  call_checked("H5Pset_obj_track_times", H5Pset_obj_track_times, gcpl.id(), false);
  return make_handle("H5Gcreate2 " + name, H5Gcreate2, location, name.c_str(), H5P_DEFAULT,
                     gcpl.id(), H5P_DEFAULT);
}

std::vector<std::string> link_names(hid_t group) {
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  hsize_t index = 0;
  call_checked("H5Literate", H5Literate, group, H5_INDEX_CRT_ORDER, H5_ITER_INC, &index,
               static_cast<H5L_iterate_t>(collect), &names);
  return names;
}

Handle open_group(hid_t location, const std::string& name) {
  return make_handle("H5Gopen2 " + name, H5Gopen2, location, name.c_str(), H5P_DEFAULT);
}

// ---------------------------------------------------------------- datasets

std::vector<hsize_t> chunk_dims_for(std::span<const hsize_t> dims, std::span<const hsize_t> max_dims,
                                    std::size_t element_size) {
  assert(dims.size() == max_dims.size() && element_size > 0);
  std::vector<hsize_t> chunk(dims.size());
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const hsize_t budget = max_dims[i] == H5S_UNLIMITED ? kChunkTargetBytes / element_size : 1;
    chunk[i] = std::max<hsize_t>(dims[i], budget);
  }
  const auto bytes = [&] {
    return std::accumulate(chunk.begin(), chunk.end(), hsize_t{element_size},
                           std::multiplies<>());
  };
  for (auto& extent : chunk) {
    while (bytes() > kChunkTargetBytes && extent > 1) extent = (extent + 1) / 2;
  }
  return chunk;
}

Handle create_dataset(hid_t location, const std::string& name, hid_t type,
                      std::span<const hsize_t> dims, const void* fill,
                      const DatasetOptions& options) {
  assert(options.deflate_level >= 1 && options.deflate_level <= 4);
  std::vector<hsize_t> max_dims = options.max_dims;
  if (max_dims.empty()) {
    std::ranges::transform(dims, std::back_inserter(max_dims),
                           [](hsize_t n) { return n == 0 ? H5S_UNLIMITED : n; });
  }
  assert(max_dims.size() == dims.size());
  Handle space = create_space(dims, max_dims);

  Handle dcpl = make_handle("H5Pcreate(dataset create)", H5Pcreate, H5P_DATASET_CREATE);
  call_checked("H5Pset_attr_creation_order", H5Pset_attr_creation_order, dcpl.id(), kCreationOrder);
  call_checked("H5Pset_obj_track_times", H5Pset_obj_track_times, dcpl.id(), false);
  const std::size_t element_size = type_size(type);
  std::size_t chunk_bytes = element_size;
  std::size_t n_chunks = 1;  // at the current extent, at least one
  if (!dims.empty()) {
    assert(options.chunk_dims.empty() || options.chunk_dims.size() == dims.size());
    const std::vector<hsize_t> chunk =
        options.chunk_dims.empty() ? chunk_dims_for(dims, max_dims, element_size) : options.chunk_dims;
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      chunk_bytes *= chunk[i];
      n_chunks *= std::max<hsize_t>((dims[i] + chunk[i] - 1) / chunk[i], 1);
    }
    call_checked("H5Pset_chunk " + name, H5Pset_chunk, dcpl.id(), static_cast<int>(chunk.size()),
                 chunk.data());
    // netCDF-C refuses filters on variable-length data (NC_STRING): "NetCDF:
    // Filter error" in nccopy, and xarray's to_netcdf() fails.
    if (call_checked("H5Tis_variable_str", H5Tis_variable_str, type) <= 0) {
      call_checked("H5Pset_shuffle", H5Pset_shuffle, dcpl.id());
      call_checked("H5Pset_deflate", H5Pset_deflate, dcpl.id(),
                   static_cast<unsigned>(options.deflate_level));
    }
  }
  if (fill) call_checked("H5Pset_fill_value " + name, H5Pset_fill_value, dcpl.id(), type, fill);

  Handle dapl = options.chunk_cache_bytes > 0
                    ? chunk_cache_plist(options.chunk_cache_bytes, chunk_bytes, n_chunks)
                    : Handle();
  return make_handle("H5Dcreate2 " + name, H5Dcreate2, location, name.c_str(), type, space.id(),
                     H5P_DEFAULT, dcpl.id(), dapl ? dapl.id() : H5P_DEFAULT);
}

Handle open_dataset(hid_t location, const std::string& name) {
  return make_handle("H5Dopen2 " + name, H5Dopen2, location, name.c_str(), H5P_DEFAULT);
}

std::vector<hsize_t> dataset_dims(hid_t dataset) {
  Handle space = make_handle("H5Dget_space", H5Dget_space, dataset);
  const int rank = call_checked("H5Sget_simple_extent_ndims", H5Sget_simple_extent_ndims, space.id());
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  call_checked("H5Sget_simple_extent_dims", H5Sget_simple_extent_dims, space.id(), dims.data(),
               nullptr);
  return dims;
}

void write_chunk(hid_t dataset, std::span<const hsize_t> offset, std::span<const unsigned char> bytes) {
  call_checked("H5Dwrite_chunk " + object_name(dataset), H5Dwrite_chunk, dataset, H5P_DEFAULT, 0u,
               offset.data(), bytes.size(), bytes.data());
}

void extend_dataset(hid_t dataset, std::span<const hsize_t> dims) {
  call_checked("H5Dset_extent " + object_name(dataset), H5Dset_extent, dataset, dims.data());
}

Handle write_string_dataset(hid_t location, const std::string& name, std::string_view text) {
  Handle type = vlen_string_type();
  Handle dataset = create_dataset(location, name, type.id(), {}, nullptr);
  const std::string copy(text);  // null-terminated, as a vlen string buffer must be
  const char* pointer = copy.c_str();
  const Handle dxpl = write_transfer_plist();
  call_checked("H5Dwrite " + name, H5Dwrite, dataset.id(), type.id(), H5S_ALL, H5S_ALL, dxpl.id(),
               &pointer);
  return dataset;
}

Handle write_string_array(hid_t location, const std::string& name, std::span<const std::string> texts) {
  const hsize_t size = texts.size();
  return write_string_array(location, name, texts, {&size, 1});
}

Handle write_string_array(hid_t location, const std::string& name, std::span<const std::string> texts,
                          std::span<const hsize_t> dims) {
  std::size_t elements = 1;
  for (hsize_t d : dims) elements *= d;
  if (elements != texts.size())
    throw std::invalid_argument("write_string_array " + name + ": " + std::to_string(texts.size()) +
                                " texts for " + std::to_string(elements) + " elements");
  Handle type = vlen_string_type();
  Handle dataset = create_dataset(location, name, type.id(), dims, nullptr);
  if (texts.empty()) return dataset;
  std::vector<const char*> pointers;
  for (const std::string& text : texts) pointers.push_back(text.c_str());
  const Handle dxpl = write_transfer_plist();
  call_checked("H5Dwrite " + name, H5Dwrite, dataset.id(), type.id(), H5S_ALL, H5S_ALL, dxpl.id(),
               pointers.data());
  return dataset;
}

std::string read_string_dataset(hid_t dataset) {
  Handle type = make_handle("H5Dget_type", H5Dget_type, dataset);
  Handle space = make_handle("H5Dget_space", H5Dget_space, dataset);
  return read_string(type.id(), space.id(), [&](hid_t mem_type, void* buffer) {
    call_checked("H5Dread(string)", H5Dread, dataset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                 buffer);
  });
}

std::vector<std::string> read_string_array(hid_t dataset) {
  Handle type = make_handle("H5Dget_type", H5Dget_type, dataset);
  const std::vector<hsize_t> dims = dataset_dims(dataset);
  if (dims.size() != 1 || call_checked("H5Tis_variable_str", H5Tis_variable_str, type.id()) <= 0)
    throw Error("read_string_array " + object_name(dataset) + ": not a 1-D variable-length string dataset");
  std::vector<char*> pointers(dims[0], nullptr);
  if (pointers.empty()) return {};
  Handle mem_type = vlen_string_type();
  Handle space = make_handle("H5Dget_space", H5Dget_space, dataset);
  call_checked("H5Dread(strings)", H5Dread, dataset, mem_type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
               pointers.data());
  std::vector<std::string> texts;
  texts.reserve(pointers.size());
  for (const char* p : pointers) texts.emplace_back(p ? p : "");
  H5Dvlen_reclaim(mem_type.id(), space.id(), H5P_DEFAULT, pointers.data());
  return texts;
}

// ---------------------------------------------------------------- attributes

void set_attribute(hid_t object, const std::string& name, std::string_view text) {
  Handle type = make_handle("H5Tcopy(H5T_C_S1)", H5Tcopy, H5T_C_S1);
  call_checked("H5Tset_size", H5Tset_size, type.id(), std::max<std::size_t>(text.size(), 1));
  call_checked("H5Tset_cset", H5Tset_cset, type.id(), H5T_CSET_UTF8);
  // An empty text is netCDF-C's empty NC_CHAR attribute: a null dataspace.
  Handle space = text.empty() ? make_handle("H5Screate(null)", H5Screate, H5S_NULL)
                              : create_space({});
  replace_attribute(object, name, type.id(), space.id(), text.empty() ? nullptr : text.data());
}

bool has_attribute(hid_t object, const std::string& name) {
  return call_checked("H5Aexists " + name, H5Aexists, object, name.c_str()) > 0;
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  Handle attribute = make_handle("H5Aopen " + name, H5Aopen, object, name.c_str(), H5P_DEFAULT);
  Handle type = make_handle("H5Aget_type " + name, H5Aget_type, attribute.id());
  Handle space = make_handle("H5Aget_space " + name, H5Aget_space, attribute.id());
  return read_string(type.id(), space.id(), [&](hid_t mem_type, void* buffer) {
    call_checked("H5Aread " + name, H5Aread, attribute.id(), mem_type, buffer);
  });
}

// ---------------------------------------------------------------- dimension scales

void set_dimension_scale(hid_t dataset, const std::string& dimension) {
  call_checked("H5DSset_scale " + dimension, H5DSset_scale, dataset, dimension.c_str());
}

void attach_dimension_scale(hid_t dataset, hid_t scale, unsigned axis) {
  call_checked("H5DSattach_scale axis " + std::to_string(axis), H5DSattach_scale, dataset, scale,
               axis);
}

bool is_dimension_scale(hid_t dataset) {
  return call_checked("H5DSis_scale", H5DSis_scale, dataset) > 0;
}

bool is_scale_attached(hid_t dataset, hid_t scale, unsigned axis) {
  return call_checked("H5DSis_attached", H5DSis_attached, dataset, scale, axis) > 0;
}

}  // namespace tailsweep::outputs
