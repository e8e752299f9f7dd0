// The /static group (static_group.hpp): the grid variable tables, block
// gathering and chunk encoding, and the envelope variables.
#include "static_group.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "chunk_codec.hpp"
#include "tailsweep/model/units.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {
namespace {

using engine::TrimPoint;
using engine::TrimStatus;

/// Deflate level of the grid chunks (the fastest; see docs/hdf5-layout.md).
constexpr int kDeflateLevel = 1;

/// Grid variables are chunked [1, pitch, block] and written a block of
/// airspeed columns at a time, once all its columns have arrived: whole
/// chunks, compressed as they complete, never rewritten. The block is as
/// wide as a 1-byte variable needs for a 10 KiB chunk, and at least as wide
/// as a 64 KiB chunk of doubles.
std::size_t block_width(std::size_t n_pitch, std::size_t n_airspeed) {
  const std::size_t for_bytes = (10u * 1024 + n_pitch - 1) / std::max<std::size_t>(n_pitch, 1);
  const std::size_t for_doubles = (64u * 1024) / (8 * std::max<std::size_t>(n_pitch, 1));
  return std::clamp<std::size_t>(std::max(for_bytes, for_doubles), 1, std::max<std::size_t>(n_airspeed, 1));
}

/// A [design, pitch, airspeed] variable: one element per trim point.
template <class T>
using GridVariable = Variable<T, TrimPoint>;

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
    {"residual", {"N2", "trim residual J = |R|^2 at the stored trim; where none, the smallest J found"}, kNaN,
     [](const TrimPoint& p) { return p.residual; }},
}};

constexpr GridVariable<std::int32_t> kIterations{
    "iterations", {"1", "damped-Newton iterations, summed over all starts"}, std::nullopt,
    [](const TrimPoint& p) { return p.iterations; }};

constexpr GridVariable<std::int32_t> kRoots{
    "roots", {"1", "number of distinct trims of the point (the stored one: smallest |alpha_out|)"}, std::nullopt,
    [](const TrimPoint& p) { return p.roots; }};

static_assert(kGridVariables == 4 + kFloatGrid.size());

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

/// The chunk [1, n_pitch, chunk_width] of `variable` for a complete block
/// (the last block of a row may be narrower than its chunk: the rest of the
/// chunk lies outside the dataset and is never read), shuffled and deflated.
/// `points` are the block's [pitch][column] points, `width` columns a row.
template <class T>
std::vector<unsigned char> encode_chunk(std::span<const TrimPoint> points, std::size_t width,
                                        std::size_t n_pitch, std::size_t chunk_width,
                                        const GridVariable<T>& variable) {
  std::vector<T> values(n_pitch * chunk_width, variable.fill.value_or(T{}));
  for (std::size_t p = 0; p < n_pitch; ++p) {
    for (std::size_t c = 0; c < width; ++c) {
      values[p * chunk_width + c] = variable.value(points[p * width + c]);
    }
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  return shuffle_deflate({bytes, values.size() * sizeof(T)}, sizeof(T), kDeflateLevel);
}

}  // namespace

void validate_static_axes(const StaticAxes& axes) {
  if (!axes.pitch_deg.empty() && !axes.airspeed_mps.empty()) {
    validate_axis(axes.pitch_deg, "StaticAxes.pitch_deg");
    validate_axis(axes.airspeed_mps, "StaticAxes.airspeed_mps");
  } else if (axes.pitch_deg.size() + axes.airspeed_mps.size() > 0) {
    throw std::invalid_argument("StaticAxes: give both pitch_deg and airspeed_mps, or neither");
  }
}

template <class Fn>
void StaticGroup::for_each_grid_variable(Fn&& fn) {
  fn(0, trimmed_.id(), kTrimmed);
  fn(1, status_.id(), kStatus);
  for (std::size_t i = 0; i < kFloatGrid.size(); ++i) fn(2 + i, float_grid_[i].id(), kFloatGrid[i]);
  fn(2 + kFloatGrid.size(), iterations_.id(), kIterations);
  fn(3 + kFloatGrid.size(), roots_.id(), kRoots);
}

StaticGroup::StaticGroup(hid_t file, std::size_t n_designs, const StaticAxes& axes)
    : n_designs_(n_designs),
      n_pitch_(axes.pitch_deg.size()),
      n_airspeed_(axes.airspeed_mps.size()),
      block_width_(block_width(n_pitch_, n_airspeed_)) {
  group_ = create_group(file, "static");
  design_ = create_coordinate<std::int32_t>(group_.id(), "design", indices(n_designs_),
                                            {"1", "design index"});
  Handle pitch = create_coordinate<double>(
      group_.id(), "pitch", axes.pitch_deg,
      {"degree", "pitch angle theta (0: hover, -90 degree: level flight)"});
  Handle airspeed = create_coordinate<double>(group_.id(), "airspeed", axes.airspeed_mps,
                                              {"m s-1", "airspeed V"});

  DatasetOptions options;
  options.chunk_dims = {1, std::max<hsize_t>(n_pitch_, 1), block_width_};
  options.deflate_level = kDeflateLevel;
  const auto grid_variable = [&](const auto& variable) {
    return create_variable(group_.id(), variable.name, {design_.id(), pitch.id(), airspeed.id()},
                           variable.metadata, variable.fill, options);
  };
  trimmed_ = grid_variable(kTrimmed);
  set_flags<std::uint8_t>(trimmed_.id(), kTrimmedFlagValues, kTrimmedFlagMeanings);
  status_ = grid_variable(kStatus);
  set_flags<std::int8_t>(status_.id(), kStatusFlagValues, kStatusFlagMeanings);
  for (std::size_t i = 0; i < kFloatGrid.size(); ++i) float_grid_[i] = grid_variable(kFloatGrid[i]);
  iterations_ = grid_variable(kIterations);
  roots_ = grid_variable(kRoots);

  v_min_ = create_variable<double>(group_.id(), "v_min", {design_.id(), pitch.id()},
                                   {"m s-1", "lowest trimmable airspeed of the pitch row"}, kNaN);
  v_max_ = create_variable<double>(group_.id(), "v_max", {design_.id(), pitch.id()},
                                   {"m s-1", "highest trimmable airspeed of the pitch row"}, kNaN);
  // A count: 0 is a value, not missing, so no _FillValue.
  intervals_ = create_variable<std::int32_t>(
      group_.id(), "intervals", {design_.id(), pitch.id()},
      {"1", "number of trimmable airspeed intervals of the pitch row"}, std::nullopt);
}

std::optional<EncodedBlock> StaticGroup::add_column(Column column) {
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
    if (block.received < width) return std::nullopt;
    complete = std::move(block);
    pending_.erase({column.design, index});
  }
  EncodedBlock encoded{column.design, first, {}};
  for_each_grid_variable([&](std::size_t k, hid_t, const auto& variable) {
    encoded.chunks[k] = encode_chunk(complete.points, width, n_pitch_, block_width_, variable);
  });
  return encoded;
}

void StaticGroup::write_block(const EncodedBlock& block) {
  const std::array<hsize_t, 3> offset{block.design, 0, block.first_column};
  for_each_grid_variable([&](std::size_t k, hid_t dataset, const auto&) {
    write_chunk(dataset, offset, block.chunks[k]);
  });
}

void StaticGroup::flush_incomplete_blocks() {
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

void StaticGroup::write_envelopes(
    const std::vector<std::optional<engine::Envelope>>& envelopes) {
  // Envelopes are made over the StaticAxes pitch rows, so their pitch is
  // already in degree (the grid's unit): no conversion here.
  std::vector<std::int32_t> row_size(n_designs_, 0);
  std::vector<double> interval_lo, interval_hi;
  std::vector<double> boundary_pitch, boundary_airspeed;
  std::vector<std::int32_t> ring_size, ring_design;
  std::vector<std::uint8_t> ring_hole;
  std::vector<std::int32_t> intervals(n_designs_ * n_pitch_, 0);  // designs never submitted: 0
  const auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
  for (std::size_t d = 0; d < n_designs_; ++d) {
    if (!envelopes[d]) continue;  // v_min, v_max stay NaN, intervals 0
    const engine::Envelope& envelope = *envelopes[d];
    const std::array<hsize_t, 2> start{d, 0};
    const std::array<hsize_t, 2> extent{1, n_pitch_};
    write_hyperslab<double>(v_min_.id(), start, extent, envelope.v_min);
    write_hyperslab<double>(v_max_.id(), start, extent, envelope.v_max);
    std::copy(envelope.intervals.begin(), envelope.intervals.end(), intervals.begin() + d * n_pitch_);
    append(interval_lo, envelope.interval_lo);
    append(interval_hi, envelope.interval_hi);
    row_size[d] = static_cast<std::int32_t>(envelope.boundary_pitch.size());
    append(boundary_pitch, envelope.boundary_pitch);
    append(boundary_airspeed, envelope.boundary_airspeed);
    append(ring_size, envelope.ring_size);
    append(ring_hole, envelope.ring_hole);
    ring_design.insert(ring_design.end(), envelope.ring_size.size(), static_cast<std::int32_t>(d));
  }
  write_dataset<std::int32_t>(intervals_.id(), intervals);

  // CF contiguous ragged array: the intervals of (design d, pitch row p)
  // are the intervals[d, p] after those of the rows before it, row-major.
  set_attribute(intervals_.id(), "sample_dimension", "interval");
  Handle interval = create_coordinate<std::int32_t>(group_.id(), "interval", indices(interval_lo.size()),
                                                    {"1", "index of a trimmable airspeed interval"});
  Handle lo = create_variable<double>(group_.id(), "interval_lo", {interval.id()},
                                      {"m s-1", "lowest airspeed of a trimmable interval of a pitch row"}, kNaN);
  write_dataset<double>(lo.id(), interval_lo);
  Handle hi = create_variable<double>(group_.id(), "interval_hi", {interval.id()},
                                      {"m s-1", "highest airspeed of a trimmable interval of a pitch row"}, kNaN);
  write_dataset<double>(hi.id(), interval_hi);

  // CF contiguous ragged arrays: the boundary of design d is the
  // row_size[d] points after those of designs 0..d-1, made of its rings
  // (ring_size points each, in order).
  Handle rows = create_variable<std::int32_t>(group_.id(), "boundary_row_size",
                                              {design_.id()},
                                              {"1", "number of boundary points of the design"},
                                              std::nullopt);
  set_attribute(rows.id(), "sample_dimension", "boundary_point");
  write_dataset<std::int32_t>(rows.id(), row_size);
  Handle point = create_coordinate<std::int32_t>(group_.id(), "boundary_point",
                                                 indices(boundary_pitch.size()),
                                                 {"1", "index of a boundary point"});
  Handle pitch = create_variable<double>(
      group_.id(), "boundary_pitch", {point.id()},
      {"degree", "pitch of the envelope boundary, closed rings per design"}, kNaN);
  write_dataset<double>(pitch.id(), boundary_pitch);
  Handle airspeed = create_variable<double>(
      group_.id(), "boundary_airspeed", {point.id()},
      {"m s-1", "airspeed of the envelope boundary, closed rings per design"}, kNaN);
  write_dataset<double>(airspeed.id(), boundary_airspeed);
  Handle ring = create_coordinate<std::int32_t>(group_.id(), "boundary_ring", indices(ring_size.size()),
                                                {"1", "index of a closed boundary ring"});
  Handle sizes = create_variable<std::int32_t>(group_.id(), "boundary_ring_size", {ring.id()},
                                               {"1", "points of the ring, the closing point included"},
                                               std::nullopt);
  set_attribute(sizes.id(), "sample_dimension", "boundary_point");
  write_dataset<std::int32_t>(sizes.id(), ring_size);
  Handle owner = create_variable<std::int32_t>(group_.id(), "boundary_ring_design", {ring.id()},
                                               {"1", "design whose boundary the ring belongs to"}, std::nullopt);
  write_dataset<std::int32_t>(owner.id(), ring_design);
  Handle hole = create_variable<std::uint8_t>(group_.id(), "boundary_ring_hole", {ring.id()},
                                              {"1", "the ring bounds an untrimmable hole of its region (1)"},
                                              std::nullopt);
  set_flags<std::uint8_t>(hole.id(), kTrimmedFlagValues, "outer hole");
  write_dataset<std::uint8_t>(hole.id(), ring_hole);
}

}  // namespace tailsweep::outputs::internal
