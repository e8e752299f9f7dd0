// The /static group of the sweep file (private to the outputs layer): the
// [design, pitch, airspeed] trim variables, written a block of airspeed
// columns at a time as whole chunks that workers encode, and at finish()
// the per-design envelopes with their CF ragged-array boundaries.
#pragma once

#include <hdf5.h>

#include <array>
#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "tailsweep/engine/envelope.hpp"
#include "tailsweep/engine/trim.hpp"
#include "tailsweep/outputs/h5.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::outputs::internal {

/// Number of [design, pitch, airspeed] variables.
constexpr std::size_t kGridVariables = 10;

/// The attribute of /static naming what it holds: "grid" (the grid and the
/// envelope) or "boundary" (a boundary-only run: the envelope alone).
inline constexpr const char* kStaticOutput = "static_output";

/// One column of the static grid: every pitch at one design and airspeed.
struct Column {
  std::size_t design;
  std::size_t airspeed_index;
  std::vector<engine::TrimPoint> points;
};

/// A complete block, every variable's chunk encoded by the filter pipeline.
struct EncodedBlock {
  std::size_t design;
  std::size_t first_column;
  std::array<std::vector<unsigned char>, kGridVariables> chunks;
};

/// Throws std::invalid_argument unless `axes` are both empty (no static
/// grid) or both finite and strictly monotonic.
void validate_static_axes(const StaticAxes& axes);

/// The /static group while the file is written.
class StaticGroup {
 public:
  /// Creates /static under `file` for `n_designs` designs over the
  /// (validated, non-empty) `axes`: coordinates, grid variables (unless
  /// axes.grid is false) and the envelope variables v_min, v_max (m/s) and
  /// intervals; the attribute static_output says which ("grid" or "boundary").
  StaticGroup(hid_t file, std::size_t n_designs, const StaticAxes& axes);

  /// Worker side, thread-safe: files the column into its block; returns the
  /// block, encoded here on the calling thread, once it is complete (never
  /// without a grid: the column is dropped).
  std::optional<EncodedBlock> add_column(Column column);
  /// Writer side: stores the encoded chunks of a block.
  void write_block(const EncodedBlock& block);
  /// After the writer stopped: writes the columns of blocks that never
  /// completed (an interrupted or partial run), column by column.
  void flush_incomplete_blocks();
  /// At finish(): writes v_min, v_max, intervals of every submitted design
  /// (`envelopes[d]`, pitch in degree, airspeed m/s), the intervals as the
  /// CF contiguous ragged arrays interval_lo, interval_hi, and the
  /// boundaries as boundary_pitch, boundary_airspeed, made of closed rings
  /// (boundary_ring_size, boundary_ring_design, boundary_ring_hole).
  void write_envelopes(const std::vector<std::optional<engine::Envelope>>& envelopes);
  /// At finish(): job_id[design, airspeed], `ids` design-major.
  void write_job_ids(std::span<const std::string> ids);

 private:
  /// Calls fn(k, dataset, GridVariable) for the k-th [design, pitch,
  /// airspeed] variable, k < kGridVariables.
  template <class Fn>
  void for_each_grid_variable(Fn&& fn);
  /// The [design, pitch, airspeed] variables over the coordinates given.
  void create_grid(hid_t pitch, hid_t airspeed);

  /// Columns of one design and airspeed block, gathered until complete;
  /// points are [pitch][column in block].
  struct Block {
    std::size_t received = 0;
    std::vector<engine::TrimPoint> points;
    std::vector<bool> present;
  };

  std::size_t n_designs_;
  std::size_t n_pitch_;
  std::size_t n_airspeed_;
  std::size_t block_width_;
  bool grid_;  // the grid variables exist
  std::mutex blocks_mutex_;                                        // guards pending_
  std::map<std::pair<std::size_t, std::size_t>, Block> pending_;  // (design, block index)

  Handle group_;
  Handle design_;    // the design coordinate of /static
  Handle airspeed_;  // its airspeed coordinate
  Handle trimmed_;
  Handle status_;
  std::array<Handle, kGridVariables - 4> float_grid_;
  Handle iterations_;
  Handle roots_;
  Handle v_min_;
  Handle v_max_;
  Handle intervals_;
};

}  // namespace tailsweep::outputs::internal
