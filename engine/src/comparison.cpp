// Static-versus-dynamic comparison of a trajectory with the exact envelope.
#include "tailsweep/engine/comparison.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace tailsweep::engine {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Index of the row nearest x, or -1 beyond the rows by more than half a spacing.
long nearest_row(std::span<const double> rows, double x) {
  if (rows.empty()) return -1;
  const auto it = std::lower_bound(rows.begin(), rows.end(), x);
  long i = it - rows.begin();
  if (i == static_cast<long>(rows.size()) || (i > 0 && x - rows[i - 1] < rows[i] - x)) --i;
  const double half = rows.size() > 1 ? 0.5 * (rows[1] - rows[0]) : 0.0;
  if (x < rows.front() - half || x > rows.back() + half) return -1;
  return i;
}

/// Airspeed distance (m/s) from V to the nearest interval; NaN if none.
double distance_to(const std::vector<AirspeedInterval>& row, double V) {
  double d = kNaN;
  for (const AirspeedInterval& i : row) {
    const double e = V < i.lo ? i.lo - V : (V > i.hi ? V - i.hi : 0.0);
    if (!(e >= d)) d = e;
  }
  return d;
}

}  // namespace

Comparison compare_with_envelope(const model::Vehicle& v, const TrimOptions& options,
                                 std::span<const double> airspeed, std::span<const double> pitch,
                                 std::span<const double> pitch_rad,
                                 const std::vector<std::vector<AirspeedInterval>>& rows, double tolerance_mps) {
  assert(airspeed.size() == pitch.size());
  assert(rows.size() == pitch_rad.size());
  TrimOptions fast = options;
  fast.method = TrimMethod::kFast;
  Comparison c;
  if (airspeed.empty()) return c;
  std::size_t outside = 0;
  bool undefined = false;
  for (std::size_t i = 0; i < airspeed.size(); ++i) {
    const long p = nearest_row(pitch_rad, pitch[i]);
    double distance = p >= 0 ? distance_to(rows[static_cast<std::size_t>(p)], airspeed[i]) : kNaN;
    bool inside = distance <= tolerance_mps;
    const bool end = i == 0 || i + 1 == airspeed.size();
    if (end && !inside && trim_point(v, airspeed[i], pitch[i], fast).status == TrimStatus::kTrimmed) inside = true;
    if (inside) distance = 0.0;
    if (i == 0) c.start_inside = inside;
    if (i + 1 == airspeed.size()) {
      c.end_inside = inside;
      c.end_distance = distance;
    }
    if (inside) continue;
    ++outside;
    if (std::isnan(distance)) undefined = true;
    else c.max_distance = std::max(c.max_distance, distance);
  }
  c.outside_fraction = static_cast<double>(outside) / static_cast<double>(airspeed.size());
  if (undefined) c.max_distance = kNaN;
  return c;
}

}  // namespace tailsweep::engine
