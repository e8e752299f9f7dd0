// Envelope from the interval rows: extremes, ragged intervals and the
// boundary rings traced around the union of the row strips.
#include "tailsweep/engine/envelope.hpp"

#include <cassert>
#include <cmath>
#include <limits>

namespace tailsweep::engine {
namespace {

/// A side of an interval strip: the low-speed side is walked down (towards
/// lower pitch), the high-speed side up, so the region stays on the left.
struct Side {
  std::size_t row;  ///< in ascending pitch order
  std::size_t k;    ///< interval of the row
  bool high;
};

class Tracer {
 public:
  explicit Tracer(const std::vector<const std::vector<AirspeedInterval>*>& rows) : rows_(rows) {}

  /// The side the boundary walks along after `s`.
  Side next(const Side& s) const {
    const std::vector<AirspeedInterval>& row = *rows_[s.row];
    const AirspeedInterval& I = row[s.k];
    if (!s.high) {  // bottom-left corner of I
      if (s.row > 0) {
        const std::vector<AirspeedInterval>& below = *rows_[s.row - 1];
        for (std::size_t j = 0; j < below.size(); ++j)
          if (below[j].lo < I.lo && I.lo < below[j].hi) {  // west along the top of J
            if (s.k > 0 && row[s.k - 1].hi > below[j].lo) return {s.row, s.k - 1, true};
            return {s.row - 1, j, false};
          }
        for (std::size_t j = 0; j < below.size(); ++j)  // east along the bottom of I
          if (below[j].lo >= I.lo && below[j].lo < I.hi) return {s.row - 1, j, false};
      }
      return {s.row, s.k, true};
    }
    // top-right corner of I
    if (s.row + 1 < rows_.size()) {
      const std::vector<AirspeedInterval>& above = *rows_[s.row + 1];
      for (std::size_t j = 0; j < above.size(); ++j)
        if (above[j].lo < I.hi && I.hi < above[j].hi) {  // east along the bottom of K
          if (s.k + 1 < row.size() && row[s.k + 1].lo < above[j].hi) return {s.row, s.k + 1, false};
          return {s.row + 1, j, true};
        }
      for (std::size_t j = above.size(); j-- > 0;)  // west along the top of I
        if (above[j].hi <= I.hi && above[j].hi > I.lo) return {s.row + 1, j, true};
    }
    return {s.row, s.k, false};
  }

 private:
  const std::vector<const std::vector<AirspeedInterval>*>& rows_;
};

}  // namespace

Envelope make_envelope(std::span<const double> pitch, const std::vector<std::vector<AirspeedInterval>>& rows) {
  const std::size_t np = pitch.size();
  assert(rows.size() == np);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Envelope e;
  e.v_min.assign(np, kNaN);
  e.v_max.assign(np, kNaN);
  e.intervals.assign(np, 0);
  for (std::size_t p = 0; p < np; ++p) {
    e.intervals[p] = static_cast<std::int32_t>(rows[p].size());
    for (const AirspeedInterval& i : rows[p]) {
      e.interval_lo.push_back(i.lo);
      e.interval_hi.push_back(i.hi);
    }
    if (!rows[p].empty()) {
      e.v_min[p] = rows[p].front().lo;
      e.v_max[p] = rows[p].back().hi;
    }
  }
  // Rows in ascending pitch, so that the walk is counterclockwise.
  const bool ascending = np < 2 || pitch[1] > pitch[0];
  std::vector<const std::vector<AirspeedInterval>*> ordered(np);
  std::vector<double> ordered_pitch(np);
  for (std::size_t r = 0; r < np; ++r) {
    const std::size_t p = ascending ? r : np - 1 - r;
    ordered[r] = &rows[p];
    ordered_pitch[r] = pitch[p];
  }
  const Tracer tracer(ordered);
  std::vector<std::vector<std::uint8_t>> seen(np);
  for (std::size_t r = 0; r < np; ++r) seen[r].assign(2 * ordered[r]->size(), 0);
  const auto visited = [&](const Side& s) -> std::uint8_t& { return seen[s.row][2 * s.k + (s.high ? 1 : 0)]; };
  for (std::size_t r = 0; r < np; ++r)
    for (std::size_t k = 0; k < ordered[r]->size(); ++k) {
      Side s{r, k, false};
      if (visited(s)) continue;
      const std::size_t first = e.boundary_pitch.size();
      double area = 0;  // of the strips' orthogonal ring in row units: sum of x dy over the sides
      while (!visited(s)) {
        visited(s) = 1;
        const std::vector<AirspeedInterval>& row = *ordered[s.row];
        const double x = s.high ? row[s.k].hi : row[s.k].lo;
        area += s.high ? x : -x;
        e.boundary_pitch.push_back(ordered_pitch[s.row]);
        e.boundary_airspeed.push_back(x);
        const Side t = tracer.next(s);
        if (t.row == s.row && t.k != s.k) {
          // Across a gap of the row, half-way to the row that bridges it:
          // a vertex there keeps the gap (a notch or a hole) outside.
          const std::size_t bridge = s.high ? s.row + 1 : s.row - 1;
          e.boundary_pitch.push_back(0.5 * (ordered_pitch[s.row] + ordered_pitch[bridge]));
          e.boundary_airspeed.push_back(0.5 * (x + (t.high ? row[t.k].hi : row[t.k].lo)));
        }
        s = t;
      }
      e.boundary_pitch.push_back(e.boundary_pitch[first]);
      e.boundary_airspeed.push_back(e.boundary_airspeed[first]);
      e.ring_size.push_back(static_cast<std::int32_t>(e.boundary_pitch.size() - first));
      e.ring_hole.push_back(area < 0 ? 1 : 0);
    }
  return e;
}

}  // namespace tailsweep::engine
