// The envelope of one design from the trimmable airspeed intervals of its
// pitch rows (corridor.hpp): per-row extremes, the intervals as ragged
// arrays, and the corridor boundary as closed rings.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tailsweep/engine/corridor.hpp"

namespace tailsweep::engine {

/// Envelope of one design. Speeds in m/s, pitch in the unit of the rows given.
struct Envelope {
  std::vector<double> v_min;            ///< per pitch row: lowest trimmable airspeed, NaN if none
  std::vector<double> v_max;            ///< per pitch row: highest trimmable airspeed, NaN if none
  std::vector<std::int32_t> intervals;  ///< per pitch row: number of trimmable intervals
  std::vector<double> interval_lo;      ///< ends of the intervals, row after row (ragged by
  std::vector<double> interval_hi;      ///< `intervals`), in increasing airspeed within a row
  std::vector<double> boundary_pitch;   ///< the rings one after another, each closed
  std::vector<double> boundary_airspeed;  ///< (first point repeated last)
  std::vector<std::int32_t> ring_size;  ///< points of each ring, closing point included
  std::vector<std::uint8_t> ring_hole;  ///< per ring: 1 if it bounds a hole of its region
};

/// The envelope of the pitch rows `pitch` (monotonic, any unit) with their
/// trimmable intervals `rows[p]` (ascending, disjoint). The boundary is
/// traced around the union of the rows, each row's intervals taken as
/// strips reaching half-way to the neighbouring rows: one vertex per
/// interval end, and where the boundary crosses a gap of a row, one
/// half-way to the row that bridges it. One ring for the outer boundary
/// of each connected region (counterclockwise in the airspeed-pitch plane)
/// and one for each hole (clockwise), so that no ring encloses an
/// untrimmable gap between two rows that trim around it.
Envelope make_envelope(std::span<const double> pitch, const std::vector<std::vector<AirspeedInterval>>& rows);

}  // namespace tailsweep::engine
