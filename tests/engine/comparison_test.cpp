// Static-versus-dynamic comparison of paths with the reference vehicle's
// exact envelope: the end points trimmed directly (hover included), the
// samples between against the intervals, distances in airspeed.
#include "tailsweep/engine/comparison.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::deg_to_rad;

/// The envelope rows of a 40 x 40 grid (pitch -100..10 deg, no row at 0).
struct Envelope40 {
  std::vector<double> pitch, airspeed;
  std::vector<std::vector<AirspeedInterval>> rows;
  Envelope40() {
    const int n = 40;
    for (int i = 0; i < n; ++i) pitch.push_back(deg_to_rad(-100 + 110.0 * i / (n - 1)));
    for (int i = 0; i < n; ++i) airspeed.push_back(26.0 * i / (n - 1));
    std::vector<std::vector<std::uint8_t>> trimmed(n, std::vector<std::uint8_t>(n));
    std::vector<std::vector<TrimVariables>> roots(n, std::vector<TrimVariables>(n));
    for (int a = 0; a < n; ++a) {
      const auto column = trim_airspeed_column(model::Vehicle{}, airspeed[a], pitch, TrimOptions{});
      for (int p = 0; p < n; ++p) {
        trimmed[p][a] = column[p].status == TrimStatus::kTrimmed;
        if (trimmed[p][a]) roots[p][a] = trim_variables(model::Vehicle{}, airspeed[a], column[p]);
      }
    }
    for (int p = 0; p < n; ++p)
      rows.push_back(row_intervals(model::Vehicle{}, TrimOptions{}, pitch[p], airspeed, trimmed[p], roots[p]));
  }
};

const Envelope40& envelope() {
  static const Envelope40 e;
  return e;
}

Comparison compare(const std::vector<double>& V, const std::vector<double>& th) {
  return compare_with_envelope(model::Vehicle{}, TrimOptions{}, V, th, envelope().pitch, envelope().rows);
}

TEST(Comparison, AHoverEndStateIsInsideThoughNoRowPassesThroughHover) {
  // A backward transition: level flight at 15 m/s, theta -85 deg, to hover.
  const std::vector<double> V{15.0, 8.0, 0.0};
  const std::vector<double> th{deg_to_rad(-85), deg_to_rad(-40), 0.0};
  const Comparison c = compare(V, th);
  EXPECT_TRUE(c.start_inside);
  EXPECT_TRUE(c.end_inside);
  EXPECT_EQ(c.end_distance, 0.0);
}

TEST(Comparison, DistanceIsTheAirspeedGapToTheNearestRowsInterval) {
  // Level flight at 5 m/s is below the level-flight minimum speed.
  const double th = envelope().pitch[4];  // about -88.7 deg
  const Comparison c = compare({5.0}, {th});
  EXPECT_FALSE(c.end_inside);
  ASSERT_FALSE(envelope().rows[4].empty());
  EXPECT_NEAR(c.end_distance, envelope().rows[4].front().lo - 5.0, 1e-12);
  EXPECT_EQ(c.max_distance, c.end_distance);
  EXPECT_DOUBLE_EQ(c.outside_fraction, 1.0);
}

TEST(Comparison, SamplesBeyondThePitchRowsAreOutsideWithoutADistance) {
  // Level flight at 15 m/s at both ends; between, a pitch above the rows.
  const Comparison c = compare({15.0, 15.0, 15.0}, {deg_to_rad(-90), deg_to_rad(40), deg_to_rad(-90)});
  EXPECT_TRUE(c.start_inside);
  EXPECT_TRUE(c.end_inside);
  EXPECT_EQ(c.end_distance, 0.0);
  EXPECT_TRUE(std::isnan(c.max_distance));
  EXPECT_DOUBLE_EQ(c.outside_fraction, 1.0 / 3.0);
}

}  // namespace
}  // namespace tailsweep::engine
