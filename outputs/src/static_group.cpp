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
#include "static_records.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {
namespace {

using engine::TrimPoint;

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

using static_records::GridVariable;
using static_records::kFloatGrid;
using static_records::kIterations;
using static_records::kStatus;
using static_records::kTrimmed;

using static_records::kRoots;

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
      block_width_(block_width(n_pitch_, n_airspeed_)),
      grid_(axes.grid) {
  namespace r = static_records;
  group_ = create_group(file, "static");
  set_attribute(group_.id(), kStaticOutput, grid_ ? "grid" : "boundary");
  design_ = create_coordinate<std::int32_t>(group_.id(), r::kDesign, indices(n_designs_));
  Handle pitch = create_coordinate<double>(group_.id(), r::kPitch, axes.pitch_deg);
  airspeed_ = create_coordinate<double>(group_.id(), r::kAirspeed, axes.airspeed_mps);
  if (grid_) create_grid(pitch.id(), airspeed_.id());
  v_min_ = create_variable<double>(group_.id(), r::kVMin, {design_.id(), pitch.id()});
  v_max_ = create_variable<double>(group_.id(), r::kVMax, {design_.id(), pitch.id()});
  intervals_ = create_variable<std::int32_t>(group_.id(), r::kIntervals, {design_.id(), pitch.id()});
}

void StaticGroup::create_grid(hid_t pitch, hid_t airspeed) {
  DatasetOptions options;
  options.chunk_dims = {1, std::max<hsize_t>(n_pitch_, 1), block_width_};
  options.deflate_level = kDeflateLevel;
  const auto grid_variable = [&](const auto& variable) {
    return create_variable(group_.id(), variable, {design_.id(), pitch, airspeed}, options);
  };
  trimmed_ = grid_variable(kTrimmed);
  status_ = grid_variable(kStatus);
  for (std::size_t i = 0; i < kFloatGrid.size(); ++i) float_grid_[i] = grid_variable(kFloatGrid[i]);
  iterations_ = grid_variable(kIterations);
  roots_ = grid_variable(kRoots);
}

std::optional<EncodedBlock> StaticGroup::add_column(Column column) {
  if (!grid_) return std::nullopt;  // a boundary-only run stores no grid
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

  namespace r = static_records;
  // CF contiguous ragged array: the intervals of (design d, pitch row p)
  // are the intervals[d, p] after those of the rows before it, row-major.
  Handle interval = create_coordinate<std::int32_t>(group_.id(), r::kInterval, indices(interval_lo.size()));
  Handle lo = create_variable<double>(group_.id(), r::kIntervalLo, {interval.id()});
  write_dataset<double>(lo.id(), interval_lo);
  Handle hi = create_variable<double>(group_.id(), r::kIntervalHi, {interval.id()});
  write_dataset<double>(hi.id(), interval_hi);
  // The boundary of design d: the row_size[d] points after those of designs
  // 0..d-1, made of its rings (boundary_ring_size points each, in order).
  Handle rows = create_variable<std::int32_t>(group_.id(), r::kBoundaryRowSize, {design_.id()});
  write_dataset<std::int32_t>(rows.id(), row_size);
  Handle point = create_coordinate<std::int32_t>(group_.id(), r::kBoundaryPoint, indices(boundary_pitch.size()));
  Handle pitch = create_variable<double>(group_.id(), r::kBoundaryPitch, {point.id()});
  write_dataset<double>(pitch.id(), boundary_pitch);
  Handle airspeed = create_variable<double>(group_.id(), r::kBoundaryAirspeed, {point.id()});
  write_dataset<double>(airspeed.id(), boundary_airspeed);
  Handle ring = create_coordinate<std::int32_t>(group_.id(), r::kBoundaryRing, indices(ring_size.size()));
  Handle sizes = create_variable<std::int32_t>(group_.id(), r::kBoundaryRingSize, {ring.id()});
  write_dataset<std::int32_t>(sizes.id(), ring_size);
  Handle owner = create_variable<std::int32_t>(group_.id(), r::kBoundaryRingDesign, {ring.id()});
  write_dataset<std::int32_t>(owner.id(), ring_design);
  Handle hole = create_variable<std::uint8_t>(group_.id(), r::kBoundaryRingHole, {ring.id()});
  write_dataset<std::uint8_t>(hole.id(), ring_hole);
}

void StaticGroup::write_job_ids(std::span<const std::string> ids) {
  create_text_variable(group_.id(), static_records::kJobId, ids, {design_.id(), airspeed_.id()});
}

}  // namespace tailsweep::outputs::internal
