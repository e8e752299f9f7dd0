// The reference vehicle's static facts (docs/model.md section 8), found by
// bisection on the trimmed/not-trimmed classification.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::deg_to_rad;

bool trims(double V, double pitch_deg) {
  return trim_point(model::Vehicle{}, V, deg_to_rad(pitch_deg), TrimOptions{}).status == TrimStatus::kTrimmed;
}

/// Bisection for the switch of `inside` between lo (value a) and hi (!a), to 1e-3.
double boundary(double lo, double hi, const std::function<bool(double)>& inside) {
  const bool a = inside(lo);
  EXPECT_NE(a, inside(hi)) << "no switch in [" << lo << ", " << hi << "]";
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) == a ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(StaticFacts, MaximalVerticalClimbSpeedIsAbout12) {
  const double v_max = boundary(5.0, 20.0, [](double V) { return trims(V, 0.0); });
  EXPECT_GT(v_max, 11.8);
  EXPECT_LT(v_max, 12.8);
}

TEST(StaticFacts, TopSpeedTrimsOnlyInAShallowDive) {
  int trimmed = 0;
  for (double th = -100.0; th <= 10.0; th += 0.25) {
    if (!trims(26.0, th)) continue;
    ++trimmed;
    EXPECT_LT(th, -90.0) << "26 m/s trims at pitch " << th;
  }
  EXPECT_GT(trimmed, 0);
}

TEST(StaticFacts, LevelFlightTrimsFromAbout10_9To24_7) {
  // model.md gives both ends to 0.1 m/s ("about"): half of that plus the
  // bisection tolerance.
  const double lo = boundary(5.0, 15.0, [](double V) { return trims(V, -90.0); });
  const double hi = boundary(15.0, 26.0, [](double V) { return trims(V, -90.0); });
  EXPECT_NEAR(lo, 10.9, 0.06);
  EXPECT_NEAR(hi, 24.7, 0.06);
}

}  // namespace
}  // namespace tailsweep::engine
