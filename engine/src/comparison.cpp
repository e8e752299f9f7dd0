// Static-versus-dynamic comparison of a trajectory with an envelope grid.
#include "tailsweep/engine/comparison.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace tailsweep::engine {
namespace {

/// Index of the grid value nearest x, or -1 beyond the grid by more than half a cell.
long nearest(std::span<const double> grid, double x) {
  if (grid.empty()) return -1;
  const auto it = std::lower_bound(grid.begin(), grid.end(), x);
  long i = it - grid.begin();
  if (i == static_cast<long>(grid.size()) || (i > 0 && x - grid[i - 1] < grid[i] - x)) --i;
  const double half = grid.size() > 1 ? 0.5 * (grid[1] - grid[0]) : 0.0;
  if (x < grid.front() - half || x > grid.back() + half) return -1;
  return i;
}

}  // namespace

Comparison compare_with_envelope(std::span<const double> airspeed, std::span<const double> pitch,
                                 std::span<const std::uint8_t> trimmed, std::span<const double> pitch_rad,
                                 std::span<const double> airspeed_mps) {
  assert(airspeed.size() == pitch.size());
  assert(trimmed.size() == pitch_rad.size() * airspeed_mps.size());
  const std::size_t na = airspeed_mps.size();
  Comparison c;
  if (airspeed.empty()) return c;
  std::size_t outside = 0;
  bool any_excursion = false, excursion_undefined = false;
  for (std::size_t i = 0; i < airspeed.size(); ++i) {
    const long a = nearest(airspeed_mps, airspeed[i]);
    const long p = nearest(pitch_rad, pitch[i]);
    const bool inside = a >= 0 && p >= 0 && trimmed[static_cast<std::size_t>(p) * na + a] != 0;
    if (i == 0) c.start_inside = inside;
    if (i + 1 == airspeed.size()) c.end_inside = inside;
    if (inside) continue;
    ++outside;
    if (a < 0) {
      excursion_undefined = true;
      continue;
    }
    double distance = std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < pitch_rad.size(); ++q)
      if (trimmed[q * na + a]) distance = std::min(distance, std::abs(pitch_rad[q] - pitch[i]));
    if (std::isinf(distance)) {
      excursion_undefined = true;
      continue;
    }
    c.max_excursion = std::max(c.max_excursion, distance);
    any_excursion = true;
  }
  c.outside_fraction = static_cast<double>(outside) / static_cast<double>(airspeed.size());
  if (excursion_undefined && !any_excursion) c.max_excursion = std::numeric_limits<double>::quiet_NaN();
  return c;
}

}  // namespace tailsweep::engine
