// SweepWriter (tailsweep/outputs/sweep_file.hpp): the constructor lays out
// /provenance, /designs and /static (docs/hdf5-layout.md); a writer thread
// owns the file while workers submit static trim columns; finish() writes
// the envelopes, the provenance and the root attributes and closes the file.
#include "tailsweep/outputs/sweep_file.hpp"

#include <tbb/concurrent_queue.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <utility>

#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/h5.hpp"
#include "chunk_codec.hpp"

namespace tailsweep::outputs {
namespace {

using engine::TrimPoint;
using engine::TrimStatus;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::string_view kFormatVersion = "1.0";

/// Grid variables are chunked [1, pitch, block] and written a block of
/// airspeed columns at a time, once all its columns have arrived: whole
/// chunks, compressed as they complete, never rewritten. The block is as
/// wide as a 1-byte variable needs for a 10 KiB chunk, and at least as wide
/// as a 64 KiB chunk of doubles.
/// Deflate level of the grid chunks (the fastest; see docs/hdf5-layout.md).
constexpr int kDeflateLevel = 1;

std::size_t block_width(std::size_t n_pitch, std::size_t n_airspeed) {
  const std::size_t for_bytes = (10u * 1024 + n_pitch - 1) / std::max<std::size_t>(n_pitch, 1);
  const std::size_t for_doubles = (64u * 1024) / (8 * std::max<std::size_t>(n_pitch, 1));
  return std::clamp<std::size_t>(std::max(for_bytes, for_doubles), 1, std::max<std::size_t>(n_airspeed, 1));
}

/// CF metadata of a variable.
struct Metadata {
  std::string_view units;      ///< UDUNITS spelling, "1" when dimensionless
  std::string_view long_name;
};

/// A [design, pitch, airspeed] variable: one element per trim point.
template <class T>
struct GridVariable {
  const char* name;
  Metadata metadata;
  std::optional<T> fill;        ///< HDF5 fill and _FillValue of never-written points;
                                ///< none where 0 is a value (HDF5's default fill, 0)
  T (*value)(const TrimPoint&);  ///< the element, in file units
};

constexpr GridVariable<std::uint8_t> kTrimmed{
    "trimmed", {"1", "trim found (1) or not (0)"}, std::nullopt,
    [](const TrimPoint& p) -> std::uint8_t { return p.status == TrimStatus::kTrimmed ? 1 : 0; }};

constexpr GridVariable<std::int8_t> kStatus{
    "status", {"1", "outcome of the trim"}, 0,
    [](const TrimPoint& p) { return static_cast<std::int8_t>(p.status); }};

constexpr std::array<std::int8_t, 5> kStatusFlagValues{
    static_cast<std::int8_t>(TrimStatus::kNotRun), static_cast<std::int8_t>(TrimStatus::kTrimmed),
    static_cast<std::int8_t>(TrimStatus::kNoTrim), static_cast<std::int8_t>(TrimStatus::kUndecided),
    static_cast<std::int8_t>(TrimStatus::kError)};
constexpr std::string_view kStatusFlagMeanings = "not_run trimmed no_trim undecided error";
constexpr std::array<std::uint8_t, 2> kTrimmedFlagValues{0, 1};
constexpr std::string_view kTrimmedFlagMeanings = "not_trimmed trimmed";

/// The floating-point grid variables; angles converted from rad to degree.
constexpr std::array<GridVariable<double>, 6> kFloatGrid{{
    {"alpha_out", {"degree", "free-stream angle of attack"}, kNaN,
     [](const TrimPoint& p) { return model::rad_to_deg(p.alpha_out); }},
    {"alpha_in", {"degree", "angle of attack in the propeller slipstream"}, kNaN,
     [](const TrimPoint& p) { return model::rad_to_deg(p.alpha_in); }},
    {"elevon", {"degree", "elevon deflection"}, kNaN,
     [](const TrimPoint& p) { return model::rad_to_deg(p.elevon); }},
    {"thrust", {"N", "total thrust of both propellers"}, kNaN,
     [](const TrimPoint& p) { return p.thrust; }},
    {"flight_path", {"degree", "flight-path angle gamma = theta + 90 degree - alpha_out"}, kNaN,
     [](const TrimPoint& p) { return model::rad_to_deg(p.flight_path); }},
    {"residual", {"N2", "trim residual J = |R|^2 at the stored point"}, kNaN,
     [](const TrimPoint& p) { return p.residual; }},
}};

constexpr GridVariable<std::int32_t> kIterations{
    "iterations", {"1", "damped-Newton iterations, summed over all starts"}, std::nullopt,
    [](const TrimPoint& p) { return p.iterations; }};

/// One column of the static grid: every pitch at one design and airspeed.
struct Column {
  std::size_t design;
  std::size_t airspeed_index;
  std::vector<TrimPoint> points;
};

/// Whether `name` can name an HDF5 link (and a netCDF variable).
bool is_valid_name(std::string_view name) {
  return !name.empty() && name != "." && name.find('/') == std::string_view::npos;
}

void validate(const DesignTable& designs) {
  if (designs.count < 1 ||
      designs.count > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("DesignTable.count = " + std::to_string(designs.count) +
                                ": must be in 1..2^31-1");
  }
  if (designs.units.size() != designs.names.size() || designs.values.size() != designs.names.size()) {
    throw std::invalid_argument("DesignTable: names, units and values must have one entry per parameter");
  }
  for (std::size_t k = 0; k < designs.names.size(); ++k) {
    const std::string& name = designs.names[k];
    if (!is_valid_name(name) || name == "design" || name == "design_id") {
      throw std::invalid_argument("DesignTable.names[" + std::to_string(k) + "] = \"" + name +
                                  "\": must be non-empty, without '/', not design or design_id");
    }
    if (std::count(designs.names.begin(), designs.names.end(), name) != 1) {
      throw std::invalid_argument("DesignTable.names: \"" + name + "\" appears twice");
    }
    if (designs.values[k].size() != designs.count) {
      throw std::invalid_argument("DesignTable.values[" + std::to_string(k) + "] (" + name +
                                  ") has " + std::to_string(designs.values[k].size()) +
                                  " values: must have count = " + std::to_string(designs.count));
    }
  }
}

void validate_axis(std::span<const double> axis, const char* field) {
  if (axis.empty()) throw std::invalid_argument(std::string(field) + " is empty");
  const bool increasing = axis.size() < 2 || axis[1] > axis[0];
  for (std::size_t i = 0; i < axis.size(); ++i) {
    const bool ordered = i == 0 || (increasing ? axis[i] > axis[i - 1] : axis[i] < axis[i - 1]);
    if (!std::isfinite(axis[i]) || !ordered) {
      throw std::invalid_argument(std::string(field) + "[" + std::to_string(i) +
                                  "]: values must be finite and strictly monotonic");
    }
  }
}

/// "1" for the spellings of a dimensionless unit ("" and "-").
std::string_view udunits(std::string_view units) {
  return units.empty() || units == "-" ? std::string_view("1") : units;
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
                         const Metadata& metadata) {
  const hsize_t size = values.size();
  Handle coordinate = create_dataset<T>(group, name, {&size, 1});
  write_dataset<T>(coordinate.id(), values);
  set_attribute(coordinate.id(), "units", metadata.units);
  set_attribute(coordinate.id(), "long_name", metadata.long_name);
  set_dimension_scale(coordinate.id(), name);
  return coordinate;
}

/// Writes `column` as the hyperslab [design, :, airspeed_index] of the grid
/// variable `dataset`.
template <class T>
void write_grid_column(hid_t dataset, const Column& column, const GridVariable<T>& variable) {
  std::vector<T> values(column.points.size());
  std::ranges::transform(column.points, values.begin(), variable.value);
  const std::array<hsize_t, 3> start{column.design, 0, column.airspeed_index};
  const std::array<hsize_t, 3> extent{1, values.size(), 1};
  write_hyperslab<T>(dataset, start, extent, values);
}

/// Columns of one design and airspeed block, gathered until complete;
/// points are [pitch][column in block].
struct Block {
  std::size_t received = 0;
  std::vector<TrimPoint> points;
  std::vector<bool> present;
};

/// Number of [design, pitch, airspeed] variables.
constexpr std::size_t kGridVariables = 3 + kFloatGrid.size();

/// A complete block, every variable's chunk encoded by the filter pipeline.
struct EncodedBlock {
  std::size_t design;
  std::size_t first_column;
  std::array<std::vector<unsigned char>, kGridVariables> chunks;
};

/// The chunk [1, n_pitch, chunk_width] of `variable` for a complete block
/// (the last block of a row may be narrower than its chunk: the rest of the
/// chunk lies outside the dataset and is never read), shuffled and deflated.
template <class T>
std::vector<unsigned char> encode_chunk(const Block& block, std::size_t n_pitch, std::size_t chunk_width,
                                        const GridVariable<T>& variable) {
  const std::size_t width = block.present.size();
  std::vector<T> values(n_pitch * chunk_width, variable.fill.value_or(T{}));
  for (std::size_t p = 0; p < n_pitch; ++p)
    for (std::size_t c = 0; c < width; ++c) values[p * chunk_width + c] = variable.value(block.points[p * width + c]);
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  return internal::shuffle_deflate({bytes, values.size() * sizeof(T)}, sizeof(T), kDeflateLevel);
}

/// 0, 1, ..., n-1 as int32 (index coordinates).
std::vector<std::int32_t> indices(std::size_t n) {
  std::vector<std::int32_t> values(n);
  std::iota(values.begin(), values.end(), 0);
  return values;
}

/// Creates the scalar variable `name` with its units and long name.
template <Numeric T>
void write_scalar_variable(hid_t group, const std::string& name, T value, const Metadata& metadata) {
  Handle variable = write_scalar_dataset<T>(group, name, value);
  set_attribute(variable.id(), "units", metadata.units);
  set_attribute(variable.id(), "long_name", metadata.long_name);
}

/// Creates the scalar string variable `name` (text has no units).
void write_text_variable(hid_t group, const std::string& name, std::string_view text,
                         std::string_view long_name) {
  Handle variable = write_string_dataset(group, name, text);
  set_attribute(variable.id(), "long_name", long_name);
}

}  // namespace

struct SweepWriter::Impl {
  Impl(const std::string& path, const DesignTable& designs, const StaticAxes& axes,
       std::size_t queue_capacity);

  void write_designs(const DesignTable& designs);
  void create_static(const StaticAxes& axes);
  template <class T>
  Handle create_grid_variable(const GridVariable<T>& variable, hid_t pitch, hid_t airspeed);

  /// Body of the writer thread: writes columns until the stop signal.
  void run();
  /// Worker side: files the column into its block; a block made complete
  /// is encoded here, on the worker, and queued for the writer.
  void add_column(Column column);
  /// Writer side: stores the encoded chunks of a block.
  void write_block(const EncodedBlock& block);
  /// After the writer stopped: writes the columns of blocks that never
  /// completed (an interrupted or partial run), column by column.
  void flush_incomplete_blocks();
  /// Calls fn(k, dataset, GridVariable) for the k-th [design, pitch,
  /// airspeed] variable, k < kGridVariables.
  template <class Fn>
  void for_each_grid_variable(Fn&& fn) {
    fn(0, trimmed_.id(), kTrimmed);
    fn(1, status_.id(), kStatus);
    for (std::size_t i = 0; i < kFloatGrid.size(); ++i) fn(2 + i, float_grid_[i].id(), kFloatGrid[i]);
    fn(2 + kFloatGrid.size(), iterations_.id(), kIterations);
  }

  /// Throws the first error of the writer thread, if any; and logic_error
  /// once finish() has begun.
  void check_accepting(const char* caller);
  void stop_writer() noexcept;
  void write_envelopes();
  void write_provenance(const RunInfo& info);
  void write_root_attributes(const RunInfo& info);
  /// Closes every object but the file.
  void close_objects() noexcept;
  /// Best effort after a failure: marks the file partial and closes it.
  void abandon() noexcept;

  std::size_t n_designs_ = 0;
  std::size_t n_pitch_ = 0;
  std::size_t n_airspeed_ = 0;
  std::size_t block_width_ = 1;
  std::mutex blocks_mutex_;                                        // guards pending_
  std::map<std::pair<std::size_t, std::size_t>, Block> pending_;  // (design, block index)

  Handle file_;
  Handle provenance_;     // created empty so that groups are in layout order
  Handle static_;
  Handle static_design_;  // the design coordinate of /static
  Handle trimmed_;
  Handle status_;
  std::array<Handle, kFloatGrid.size()> float_grid_;
  Handle iterations_;
  Handle v_min_;
  Handle v_max_;
  Handle intervals_;

  tbb::concurrent_bounded_queue<std::optional<EncodedBlock>> queue_;  // nullopt: stop
  std::mutex mutex_;                                          // guards error_, envelopes_
  std::exception_ptr error_;
  std::vector<std::optional<engine::Envelope>> envelopes_;
  std::atomic<bool> accepting_{true};  // until finish() or the destructor begins
  std::thread writer_;                 // started last: nothing after it may throw
};

SweepWriter::Impl::Impl(const std::string& path, const DesignTable& designs,
                        const StaticAxes& axes, std::size_t queue_capacity)
    : n_designs_(designs.count),
      n_pitch_(axes.pitch_deg.size()),
      n_airspeed_(axes.airspeed_mps.size()),
      block_width_(block_width(n_pitch_, n_airspeed_)) {
  validate(designs);
  validate_axis(axes.pitch_deg, "StaticAxes.pitch_deg");
  validate_axis(axes.airspeed_mps, "StaticAxes.airspeed_mps");
  if (queue_capacity < 1) throw std::invalid_argument("SweepWriter queue_capacity = 0: must be >= 1");
  queue_.set_capacity(static_cast<std::ptrdiff_t>(queue_capacity));
  envelopes_.resize(n_designs_);

  file_ = create_file(path);
  provenance_ = create_group(file_.id(), "provenance");
  write_designs(designs);
  create_static(axes);
  writer_ = std::thread([this] { run(); });
}

void SweepWriter::Impl::write_designs(const DesignTable& designs) {
  Handle group = create_group(file_.id(), "designs");
  const std::vector<std::int32_t> ids = indices(n_designs_);
  Handle design = create_coordinate<std::int32_t>(group.id(), "design", ids, {"1", "design index"});
  Handle design_id = create_variable<std::int32_t>(
      group.id(), "design_id", {design.id()},
      {"1", "design identifier: index of the design in the sweep"}, std::nullopt);
  write_dataset<std::int32_t>(design_id.id(), ids);
  for (std::size_t k = 0; k < designs.names.size(); ++k) {
    const std::string long_name = "vehicle parameter " + designs.names[k] + " (docs/model.md section 7)";
    Handle parameter = create_variable<double>(group.id(), designs.names[k], {design.id()},
                                               {udunits(designs.units[k]), long_name}, kNaN);
    write_dataset<double>(parameter.id(), designs.values[k]);
  }
}

template <class T>
Handle SweepWriter::Impl::create_grid_variable(const GridVariable<T>& variable, hid_t pitch,
                                               hid_t airspeed) {
  DatasetOptions options;
  options.chunk_dims = {1, std::max<hsize_t>(n_pitch_, 1), block_width_};
  options.deflate_level = kDeflateLevel;
  return create_variable<T>(static_.id(), variable.name, {static_design_.id(), pitch, airspeed},
                            variable.metadata, variable.fill, options);
}

void SweepWriter::Impl::create_static(const StaticAxes& axes) {
  static_ = create_group(file_.id(), "static");
  static_design_ = create_coordinate<std::int32_t>(static_.id(), "design", indices(n_designs_),
                                                   {"1", "design index"});
  Handle pitch = create_coordinate<double>(
      static_.id(), "pitch", axes.pitch_deg,
      {"degree", "pitch angle theta (0: hover, -90 degree: level flight)"});
  Handle airspeed = create_coordinate<double>(static_.id(), "airspeed", axes.airspeed_mps,
                                              {"m s-1", "airspeed V"});

  const auto grid_variable = [&](const auto& variable) {
    return create_grid_variable(variable, pitch.id(), airspeed.id());
  };
  trimmed_ = grid_variable(kTrimmed);
  set_attribute<std::uint8_t>(trimmed_.id(), "flag_values", kTrimmedFlagValues);
  set_attribute(trimmed_.id(), "flag_meanings", kTrimmedFlagMeanings);
  status_ = grid_variable(kStatus);
  set_attribute<std::int8_t>(status_.id(), "flag_values", kStatusFlagValues);
  set_attribute(status_.id(), "flag_meanings", kStatusFlagMeanings);
  for (std::size_t i = 0; i < kFloatGrid.size(); ++i) float_grid_[i] = grid_variable(kFloatGrid[i]);
  iterations_ = grid_variable(kIterations);

  v_min_ = create_variable<double>(static_.id(), "v_min", {static_design_.id(), pitch.id()},
                                   {"m s-1", "lowest trimmable airspeed of the pitch row"}, kNaN);
  v_max_ = create_variable<double>(static_.id(), "v_max", {static_design_.id(), pitch.id()},
                                   {"m s-1", "highest trimmable airspeed of the pitch row"}, kNaN);
  // A count: 0 is a value, not missing, so no _FillValue.
  intervals_ = create_variable<std::int32_t>(
      static_.id(), "intervals", {static_design_.id(), pitch.id()},
      {"1", "number of trimmable airspeed intervals of the pitch row"}, std::nullopt);
}

void SweepWriter::Impl::run() {
  std::optional<EncodedBlock> item;
  for (;;) {
    try {
      queue_.pop(item);
    } catch (const tbb::user_abort&) {
      return;  // stop_writer() could not queue the stop signal
    }
    if (!item) return;
    {
      // After an error keep draining, so that no submitter blocks forever.
      const std::lock_guard lock(mutex_);
      if (error_) continue;
    }
    try {
      write_block(*item);
    } catch (...) {
      const std::lock_guard lock(mutex_);
      error_ = std::current_exception();
    }
  }
}

void SweepWriter::Impl::add_column(Column column) {
  const std::size_t index = column.airspeed_index / block_width_;
  const std::size_t first = index * block_width_;
  const std::size_t width = std::min(block_width_, n_airspeed_ - first);
  Block complete;
  {
    const std::lock_guard lock(blocks_mutex_);
    Block& block = pending_[{column.design, index}];
    if (block.points.empty()) {
      block.points.resize(n_pitch_ * width);
      block.present.assign(width, false);
    }
    const std::size_t c = column.airspeed_index - first;
    for (std::size_t p = 0; p < n_pitch_; ++p) block.points[p * width + c] = column.points[p];
    if (!block.present[c]) ++block.received;
    block.present[c] = true;
    if (block.received < width) return;
    complete = std::move(block);
    pending_.erase({column.design, index});
  }
  EncodedBlock encoded{column.design, first, {}};
  for_each_grid_variable([&](std::size_t k, hid_t, const auto& variable) {
    encoded.chunks[k] = encode_chunk(complete, n_pitch_, block_width_, variable);
  });
  queue_.push(std::move(encoded));
}

void SweepWriter::Impl::write_block(const EncodedBlock& block) {
  const std::array<hsize_t, 3> offset{block.design, 0, block.first_column};
  for_each_grid_variable([&](std::size_t k, hid_t dataset, const auto&) {
    write_chunk(dataset, offset, block.chunks[k]);
  });
}

void SweepWriter::Impl::flush_incomplete_blocks() {
  for (const auto& [key, block] : pending_) {
    const std::size_t width = block.present.size();
    for (std::size_t c = 0; c < width; ++c) {
      if (!block.present[c]) continue;
      Column column{key.first, key.second * block_width_ + c, std::vector<TrimPoint>(n_pitch_)};
      for (std::size_t p = 0; p < n_pitch_; ++p) column.points[p] = block.points[p * width + c];
      for_each_grid_variable([&](std::size_t, hid_t dataset, const auto& variable) {
        write_grid_column(dataset, column, variable);
      });
    }
  }
  pending_.clear();
}

void SweepWriter::Impl::check_accepting(const char* caller) {
  if (!accepting_) throw std::logic_error(std::string(caller) + " after finish()");
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void SweepWriter::Impl::stop_writer() noexcept {
  try {
    queue_.push(std::nullopt);
  } catch (...) {
    queue_.abort();  // out of memory: wake the writer, which then ends by exception
  }
  if (writer_.joinable()) writer_.join();
}

void SweepWriter::Impl::write_envelopes() {
  // Envelopes come from engine::extract_envelope over the StaticAxes grid, so
  // their pitch is already in degree (the grid's unit): no conversion here.
  std::vector<std::int32_t> row_size(n_designs_, 0);
  std::vector<double> boundary_pitch;
  std::vector<double> boundary_airspeed;
  for (std::size_t d = 0; d < n_designs_; ++d) {
    if (!envelopes_[d]) continue;  // v_min, v_max stay NaN, intervals 0
    const engine::Envelope& envelope = *envelopes_[d];
    const std::array<hsize_t, 2> start{d, 0};
    const std::array<hsize_t, 2> extent{1, n_pitch_};
    write_hyperslab<double>(v_min_.id(), start, extent, envelope.v_min);
    write_hyperslab<double>(v_max_.id(), start, extent, envelope.v_max);
    write_hyperslab<std::int32_t>(intervals_.id(), start, extent, envelope.intervals);
    row_size[d] = static_cast<std::int32_t>(envelope.boundary_pitch.size());
    boundary_pitch.insert(boundary_pitch.end(), envelope.boundary_pitch.begin(),
                          envelope.boundary_pitch.end());
    boundary_airspeed.insert(boundary_airspeed.end(), envelope.boundary_airspeed.begin(),
                             envelope.boundary_airspeed.end());
  }

  // CF contiguous ragged array: the boundary of design d is the row_size[d]
  // points after those of designs 0..d-1.
  Handle rows = create_variable<std::int32_t>(static_.id(), "boundary_row_size",
                                              {static_design_.id()},
                                              {"1", "number of boundary points of the design"},
                                              std::nullopt);
  set_attribute(rows.id(), "sample_dimension", "boundary_point");
  write_dataset<std::int32_t>(rows.id(), row_size);
  Handle point = create_coordinate<std::int32_t>(static_.id(), "boundary_point",
                                                 indices(boundary_pitch.size()),
                                                 {"1", "index of a boundary point"});
  Handle pitch = create_variable<double>(
      static_.id(), "boundary_pitch", {point.id()},
      {"degree", "pitch of the envelope boundary, a closed polyline per design"}, kNaN);
  write_dataset<double>(pitch.id(), boundary_pitch);
  Handle airspeed = create_variable<double>(
      static_.id(), "boundary_airspeed", {point.id()},
      {"m s-1", "airspeed of the envelope boundary, a closed polyline per design"}, kNaN);
  write_dataset<double>(airspeed.id(), boundary_airspeed);
}

void SweepWriter::Impl::write_provenance(const RunInfo& info) {
  const hid_t group = provenance_.id();
  write_text_variable(group, "spec_json", info.spec_json, "sweep specification as run (JSON)");
  write_text_variable(group, "vehicle_json", info.vehicle_json,
                      "base vehicle, keys of docs/model.md section 7 (JSON)");
  write_text_variable(group, "build", info.build, "compiler and flags of the build");
  write_text_variable(group, "host", info.host, "host that ran the sweep");
  // Counts and times are scalar variables rather than attributes, so that
  // xarray shows them with their units next to the texts.
  write_scalar_variable<std::int32_t>(group, "threads", info.threads, {"1", "worker threads"});
  write_scalar_variable<std::int32_t>(group, "ranks", info.ranks, {"1", "MPI ranks"});
  write_text_variable(group, "started", info.started, "start of the run, ISO 8601 UTC");
  write_text_variable(group, "finished", info.finished, "end of the run, ISO 8601 UTC");
  write_scalar_variable<double>(group, "wall_s", info.wall_s, {"s", "wall-clock time of the run"});
  for (const auto& [status, count] : info.job_counts) {
    const std::string long_name = "number of jobs that ended with status " + status;
    write_scalar_variable<std::int64_t>(group, "jobs_" + status, count, {"1", long_name});
  }
}

void SweepWriter::Impl::write_root_attributes(const RunInfo& info) {
  const hid_t root = file_.id();
  set_attribute(root, "Conventions", "CF-1.8");
  set_attribute(root, "title", info.title);
  set_attribute(root, "source", info.source);
  set_attribute(root, "format_version", kFormatVersion);
  set_attribute(root, "created", info.started);
  set_attribute<std::uint64_t>(root, "seed", info.seed);
  set_attribute(root, "run_status", info.complete ? "complete" : "partial");
}

void SweepWriter::Impl::close_objects() noexcept {
  for (Handle* handle : {&intervals_, &v_max_, &v_min_, &iterations_, &status_, &trimmed_,
                         &static_design_, &static_, &provenance_}) {
    *handle = Handle();
  }
  for (Handle& handle : float_grid_) handle = Handle();
}

void SweepWriter::Impl::abandon() noexcept {
  try {
    if (!error_) flush_incomplete_blocks();  // keep what finished
  } catch (...) {
    // Best effort: the file is marked partial below either way.
  }
  close_objects();
  if (!file_) return;
  try {
    set_attribute(file_.id(), "run_status", "partial");
  } catch (...) {
    // The file may be unusable; closing it below is all that is left to do.
  }
  file_ = Handle();
}

SweepWriter::SweepWriter(const std::string& path, const DesignTable& designs,
                         const StaticAxes& axes, std::size_t queue_capacity)
    : impl_(std::make_unique<Impl>(path, designs, axes, queue_capacity)) {}

SweepWriter::~SweepWriter() {
  if (!impl_->accepting_.exchange(false)) return;  // finish() ran
  impl_->stop_writer();
  impl_->abandon();
}

void SweepWriter::submit_static_column(std::size_t design, std::size_t airspeed_index,
                                       std::vector<engine::TrimPoint> column) {
  if (design >= impl_->n_designs_ || airspeed_index >= impl_->n_airspeed_ ||
      column.size() != impl_->n_pitch_) {
    throw std::invalid_argument("submit_static_column(design " + std::to_string(design) +
                                ", airspeed_index " + std::to_string(airspeed_index) + ", " +
                                std::to_string(column.size()) + " points): the grid has " +
                                std::to_string(impl_->n_designs_) + " designs, " +
                                std::to_string(impl_->n_airspeed_) + " airspeeds, " +
                                std::to_string(impl_->n_pitch_) + " pitches");
  }
  impl_->check_accepting("submit_static_column");
  impl_->add_column(Column{design, airspeed_index, std::move(column)});
}

void SweepWriter::submit_envelope(std::size_t design, engine::Envelope envelope) {
  const std::size_t n_pitch = impl_->n_pitch_;
  if (design >= impl_->n_designs_ || envelope.v_min.size() != n_pitch ||
      envelope.v_max.size() != n_pitch || envelope.intervals.size() != n_pitch ||
      envelope.boundary_pitch.size() != envelope.boundary_airspeed.size()) {
    throw std::invalid_argument("submit_envelope(design " + std::to_string(design) +
                                "): needs design < " + std::to_string(impl_->n_designs_) +
                                ", v_min, v_max, intervals of " + std::to_string(n_pitch) +
                                " rows and boundary_pitch, boundary_airspeed of equal length");
  }
  impl_->check_accepting("submit_envelope");
  const std::lock_guard lock(impl_->mutex_);
  if (impl_->envelopes_[design]) {
    throw std::invalid_argument("submit_envelope: design " + std::to_string(design) +
                                " was already submitted");
  }
  impl_->envelopes_[design] = std::move(envelope);
}

void SweepWriter::finish(const RunInfo& info) {
  for (const auto& [status, count] : info.job_counts) {
    if (!is_valid_name(status)) {
      throw std::invalid_argument("RunInfo.job_counts: status \"" + status +
                                  "\" must be non-empty and without '/'");
    }
  }
  if (!impl_->accepting_.exchange(false)) throw std::logic_error("SweepWriter::finish called twice");
  impl_->stop_writer();
  try {
    if (impl_->error_) std::rethrow_exception(impl_->error_);
    impl_->flush_incomplete_blocks();
    impl_->write_envelopes();
    impl_->write_provenance(info);
    impl_->write_root_attributes(info);
    impl_->close_objects();
    impl_->file_.close();
  } catch (...) {
    impl_->abandon();
    throw;
  }
}

}  // namespace tailsweep::outputs
