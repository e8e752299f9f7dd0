// Envelope extraction: trimmable airspeed runs per pitch row and the
// corridor boundary polyline.
#include "tailsweep/engine/envelope.hpp"

#include <cassert>
#include <cmath>
#include <limits>

namespace tailsweep::engine {

Envelope extract_envelope(std::span<const std::uint8_t> trimmed, std::span<const double> pitch,
                          std::span<const double> airspeed) {
  const std::size_t np = pitch.size();
  const std::size_t na = airspeed.size();
  assert(trimmed.size() == np * na);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Envelope e;
  e.v_min.assign(np, kNaN);
  e.v_max.assign(np, kNaN);
  e.intervals.assign(np, 0);
  for (std::size_t p = 0; p < np; ++p) {
    bool inside = false;
    for (std::size_t a = 0; a < na; ++a) {
      const bool t = trimmed[p * na + a] != 0;
      if (t) {
        const double V = airspeed[a];
        if (std::isnan(e.v_min[p]) || V < e.v_min[p]) e.v_min[p] = V;
        if (std::isnan(e.v_max[p]) || V > e.v_max[p]) e.v_max[p] = V;
        if (!inside) ++e.intervals[p];
      }
      inside = t;
    }
  }
  // Up the low-speed side, back down the high-speed side, closed.
  for (std::size_t p = 0; p < np; ++p)
    if (e.intervals[p] > 0) {
      e.boundary_pitch.push_back(pitch[p]);
      e.boundary_airspeed.push_back(e.v_min[p]);
    }
  for (std::size_t p = np; p-- > 0;)
    if (e.intervals[p] > 0) {
      e.boundary_pitch.push_back(pitch[p]);
      e.boundary_airspeed.push_back(e.v_max[p]);
    }
  if (!e.boundary_pitch.empty()) {
    e.boundary_pitch.push_back(e.boundary_pitch.front());
    e.boundary_airspeed.push_back(e.boundary_airspeed.front());
  }
  return e;
}

}  // namespace tailsweep::engine
