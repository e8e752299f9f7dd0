// Envelope extraction on small hand-made grids.
#include "tailsweep/engine/envelope.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace tailsweep::engine {
namespace {

TEST(Envelope, RowsGiveTheirIntervalsAndTheBoundaryCloses) {
  const std::vector<double> pitch{-90, -45, 0};
  const std::vector<double> airspeed{0, 5, 10, 15};
  // rows (pitch) x columns (airspeed)
  const std::vector<std::uint8_t> t{0, 1, 1, 1,   //
                                    1, 0, 1, 0,   //
                                    0, 0, 0, 0};
  const Envelope e = extract_envelope(t, pitch, airspeed);
  EXPECT_EQ(e.v_min[0], 5);
  EXPECT_EQ(e.v_max[0], 15);
  EXPECT_EQ(e.intervals[0], 1);
  EXPECT_EQ(e.v_min[1], 0);
  EXPECT_EQ(e.v_max[1], 10);
  EXPECT_EQ(e.intervals[1], 2);
  EXPECT_TRUE(std::isnan(e.v_min[2]));
  EXPECT_EQ(e.intervals[2], 0);
  // Up the low side (2 rows), down the high side (2 rows), closed: 5 points.
  ASSERT_EQ(e.boundary_pitch.size(), 5u);
  EXPECT_EQ(e.boundary_pitch.front(), e.boundary_pitch.back());
  EXPECT_EQ(e.boundary_airspeed.front(), e.boundary_airspeed.back());
  EXPECT_EQ(e.boundary_airspeed[2], 10);
}

TEST(Envelope, EmptyGridHasNoBoundary) {
  const std::vector<double> pitch{0, 1};
  const std::vector<double> airspeed{0, 1};
  const Envelope e = extract_envelope(std::vector<std::uint8_t>(4, 0), pitch, airspeed);
  EXPECT_TRUE(e.boundary_pitch.empty());
  EXPECT_TRUE(std::isnan(e.v_max[1]));
}

}  // namespace
}  // namespace tailsweep::engine
