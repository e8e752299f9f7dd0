// Envelope extraction from a classified (pitch x airspeed) trim grid: the
// trimmable airspeed intervals of every pitch row and the corridor boundary.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace tailsweep::engine {

/// Envelope of one design. Speeds in m/s, pitch in the grid's unit.
struct Envelope {
  std::vector<double> v_min;      ///< per pitch row: lowest trimmable airspeed, NaN if none
  std::vector<double> v_max;      ///< per pitch row: highest trimmable airspeed, NaN if none
  std::vector<std::int32_t> intervals;  ///< per pitch row: number of trimmable runs
  std::vector<double> boundary_pitch;     ///< closed polyline (first point repeated last)
  std::vector<double> boundary_airspeed;
};

/// `trimmed` is row-major [pitch][airspeed] (nonzero = trimmable); `pitch`
/// and `airspeed` are the grid coordinates (any monotonic order).
/// The boundary runs up the v_min side and back down the v_max side of the
/// rows that trim, so it encloses every trimmable point.
Envelope extract_envelope(std::span<const std::uint8_t> trimmed, std::span<const double> pitch,
                          std::span<const double> airspeed);

}  // namespace tailsweep::engine
