// Static versus dynamic: where a transition's pitch-airspeed path runs
// relative to the static trim envelope of the same design (the paper's
// section 3.8, Fig. 25).
#pragma once

#include <cstdint>
#include <span>

namespace tailsweep::engine {

/// Comparison of one trajectory with one design's static envelope.
struct Comparison {
  bool start_inside = false;   ///< the first sample lies in a trimmable grid cell
  bool end_inside = false;     ///< the last sample does
  double outside_fraction = 0; ///< share of samples outside the envelope, 0..1
  double max_excursion = 0;    ///< largest pitch distance (rad) from a sample outside
                               ///< to the nearest trimmable pitch at its airspeed;
                               ///< NaN if no airspeed column it visits trims at all
};

/// `trimmed` is row-major [pitch][airspeed] over the ascending grids
/// `pitch_rad` and `airspeed_mps`; `airspeed` and `pitch` are the samples
/// (m/s, rad). A sample is inside if the nearest grid point trims; samples
/// beyond the grid are outside.
Comparison compare_with_envelope(std::span<const double> airspeed, std::span<const double> pitch,
                                 std::span<const std::uint8_t> trimmed, std::span<const double> pitch_rad,
                                 std::span<const double> airspeed_mps);

}  // namespace tailsweep::engine
