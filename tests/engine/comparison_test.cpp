// Static-versus-dynamic comparison on a hand-made envelope.
#include "tailsweep/engine/comparison.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace tailsweep::engine {
namespace {

// Pitch rows 0, 1, 2 (rad) x airspeed columns 0, 5, 10 (m/s); the middle
// row trims at 5 and 10 m/s, the top row at 10 m/s.
const std::vector<double> kPitch{0, 1, 2};
const std::vector<double> kSpeed{0, 5, 10};
const std::vector<std::uint8_t> kTrimmed{0, 0, 0,   //
                                         0, 1, 1,   //
                                         0, 0, 1};

TEST(Comparison, CountsSamplesOutsideAndTheirPitchDistance) {
  const std::vector<double> V{5, 5.4, 9.8, 10, 5};
  const std::vector<double> th{1, 0.9, 2.1, 0.2, 0.0};
  const Comparison c = compare_with_envelope(V, th, kTrimmed, kPitch, kSpeed);
  EXPECT_TRUE(c.start_inside);
  EXPECT_FALSE(c.end_inside);
  EXPECT_DOUBLE_EQ(c.outside_fraction, 2.0 / 5.0);
  // (10, 0.2) is nearest row 0, outside; the nearest trimmable pitch at
  // 10 m/s is 1: 0.8 rad. (5, 0) is 1 rad from row 1.
  EXPECT_DOUBLE_EQ(c.max_excursion, 1.0);
}

TEST(Comparison, ASpeedWithoutAnyTrimHasNoExcursion) {
  const std::vector<double> V{0, 0};
  const std::vector<double> th{0, 1};
  const Comparison c = compare_with_envelope(V, th, kTrimmed, kPitch, kSpeed);
  EXPECT_DOUBLE_EQ(c.outside_fraction, 1.0);
  EXPECT_TRUE(std::isnan(c.max_excursion));
}

TEST(Comparison, SamplesBeyondTheGridAreOutside) {
  const std::vector<double> V{30};
  const std::vector<double> th{1};
  EXPECT_DOUBLE_EQ(compare_with_envelope(V, th, kTrimmed, kPitch, kSpeed).outside_fraction, 1.0);
}

}  // namespace
}  // namespace tailsweep::engine
