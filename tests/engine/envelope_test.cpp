// Envelopes from hand-made interval rows: extremes, ragged intervals, and
// boundary rings that follow notches and holes instead of enclosing them.
#include "tailsweep/engine/envelope.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace tailsweep::engine {
namespace {

using Rows = std::vector<std::vector<AirspeedInterval>>;

/// Even-odd point-in-polygon test of (V, pitch) against ring `r` of `e`.
bool in_ring(const Envelope& e, std::size_t r, double V, double pitch) {
  std::size_t first = 0;
  for (std::size_t k = 0; k < r; ++k) first += e.ring_size[k];
  bool inside = false;
  for (std::size_t i = first; i + 1 < first + e.ring_size[r]; ++i) {
    const double y0 = e.boundary_pitch[i], y1 = e.boundary_pitch[i + 1];
    const double x0 = e.boundary_airspeed[i], x1 = e.boundary_airspeed[i + 1];
    if ((y0 > pitch) != (y1 > pitch) && V < x0 + (pitch - y0) * (x1 - x0) / (y1 - y0)) inside = !inside;
  }
  return inside;
}

TEST(Envelope, RowsGiveTheirExtremesAndRaggedIntervals) {
  const std::vector<double> pitch{-90, -45, 0};
  const Rows rows{{{5, 15}}, {{0, 2.5}, {7.5, 10}}, {}};
  const Envelope e = make_envelope(pitch, rows);
  EXPECT_EQ(e.v_min[0], 5);
  EXPECT_EQ(e.v_max[0], 15);
  EXPECT_EQ(e.intervals[0], 1);
  EXPECT_EQ(e.v_min[1], 0);
  EXPECT_EQ(e.v_max[1], 10);
  EXPECT_EQ(e.intervals[1], 2);
  EXPECT_TRUE(std::isnan(e.v_min[2]));
  EXPECT_EQ(e.intervals[2], 0);
  EXPECT_EQ(e.interval_lo, (std::vector<double>{5, 0, 7.5}));
  EXPECT_EQ(e.interval_hi, (std::vector<double>{15, 2.5, 10}));
  // Two regions ([0, 2.5] at -45 deg touches no interval of another row):
  // a ring through four ends and one through two, each closed.
  ASSERT_EQ(e.ring_size, (std::vector<std::int32_t>{5, 3}));
  for (const std::size_t last : {4u, 7u}) {
    const std::size_t first = last == 4 ? 0 : 5;
    EXPECT_EQ(e.boundary_pitch[first], e.boundary_pitch[last]);
    EXPECT_EQ(e.boundary_airspeed[first], e.boundary_airspeed[last]);
  }
  EXPECT_EQ(e.ring_hole, (std::vector<std::uint8_t>{0, 0}));
}

TEST(Envelope, ANotchStaysOutsideTheRing) {
  // Rows 1 and 2 split at (3, 6): a notch open at the top, no hole.
  const std::vector<double> pitch{0, 1, 2};
  const Rows rows{{{0, 10}}, {{0, 3}, {6, 10}}, {{0, 3}, {6, 10}}};
  const Envelope e = make_envelope(pitch, rows);
  ASSERT_EQ(e.ring_size.size(), 1u);
  EXPECT_FALSE(in_ring(e, 0, 4.5, 1.8));  // in the notch
  EXPECT_TRUE(in_ring(e, 0, 1.5, 1.8));
  EXPECT_TRUE(in_ring(e, 0, 8.0, 1.8));
  EXPECT_TRUE(in_ring(e, 0, 4.5, 0.2));
}

TEST(Envelope, AHoleGetsItsOwnRing) {
  const std::vector<double> pitch{0, 1, 2};
  const Rows rows{{{0, 10}}, {{0, 3}, {6, 10}}, {{0, 10}}};
  const Envelope e = make_envelope(pitch, rows);
  ASSERT_EQ(e.ring_size.size(), 2u);
  EXPECT_EQ(e.ring_hole[0] + e.ring_hole[1], 1);
  const std::size_t hole = e.ring_hole[0] ? 0 : 1;
  EXPECT_TRUE(in_ring(e, hole, 4.5, 1.0));
  EXPECT_TRUE(in_ring(e, 1 - hole, 4.5, 1.0));  // the outer ring holds it: even-odd, it is outside
  EXPECT_FALSE(in_ring(e, hole, 1.5, 1.0));
}

TEST(Envelope, SeparateRegionsGetSeparateRings) {
  const std::vector<double> pitch{0, 1};
  const Rows rows{{{0, 2}, {5, 7}}, {{0, 2}, {5, 7}}};
  const Envelope e = make_envelope(pitch, rows);
  ASSERT_EQ(e.ring_size.size(), 2u);
  EXPECT_EQ(e.ring_hole, (std::vector<std::uint8_t>{0, 0}));
  EXPECT_TRUE(in_ring(e, 0, 1, 0.5) != in_ring(e, 1, 1, 0.5));
  EXPECT_FALSE(in_ring(e, 0, 3.5, 0.5) || in_ring(e, 1, 3.5, 0.5));
}

TEST(Envelope, DescendingPitchGivesTheSameRings) {
  const Rows rows{{{0, 10}}, {{0, 3}, {6, 10}}, {{0, 3}, {6, 10}}};
  const Rows reversed(rows.rbegin(), rows.rend());
  const Envelope a = make_envelope(std::vector<double>{0, 1, 2}, rows);
  const Envelope b = make_envelope(std::vector<double>{2, 1, 0}, reversed);
  EXPECT_EQ(a.boundary_pitch, b.boundary_pitch);
  EXPECT_EQ(a.boundary_airspeed, b.boundary_airspeed);
}

TEST(Envelope, NoTrimHasNoBoundary) {
  const Envelope e = make_envelope(std::vector<double>{0, 1}, Rows(2));
  EXPECT_TRUE(e.boundary_pitch.empty());
  EXPECT_TRUE(e.ring_size.empty());
  EXPECT_TRUE(std::isnan(e.v_max[1]));
}

}  // namespace
}  // namespace tailsweep::engine
