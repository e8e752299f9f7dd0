// The `fast` method decides every point exactly: no undecided point on the
// paper grid, every root found and the documented one stored, certified no
// trims carrying their smallest residual.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::deg_to_rad;
using model::rad_to_deg;

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = a + (b - a) * i / (n - 1);
  return x;
}

TEST(TrimDecided, NoPointOfThePaperGridIsUndecided) {
  const model::Vehicle v;
  const TrimOptions o;
  std::vector<double> pitch = linspace(-100, 10, 300);
  for (double& p : pitch) p = deg_to_rad(p);
  std::array<int, 5> counts{};
  for (const double V : linspace(0, 26, 300))
    for (const TrimPoint& p : trim_airspeed_column(v, V, pitch, o)) {
      ++counts[static_cast<int>(p.status)];
      if (p.status == TrimStatus::kTrimmed) {
        EXPECT_LT(p.residual, o.polish_tolerance);
        EXPECT_GE(p.roots, 1);
      } else {
        ASSERT_EQ(p.status, TrimStatus::kNoTrim) << "V " << V << ", pitch " << rad_to_deg(p.flight_path);
        // The smallest residual found, and no root: J above the polish tolerance.
        EXPECT_GE(p.residual, o.polish_tolerance);
        EXPECT_EQ(p.roots, 0);
      }
    }
  EXPECT_EQ(counts[static_cast<int>(TrimStatus::kUndecided)], 0);
  EXPECT_EQ(counts[static_cast<int>(TrimStatus::kError)], 0);
  // The envelope covers a good part of the grid but not all of it.
  EXPECT_GT(counts[static_cast<int>(TrimStatus::kTrimmed)], 90000 / 5);
  EXPECT_GT(counts[static_cast<int>(TrimStatus::kNoTrim)], 90000 / 5);
}

/// Every root that a damped-Newton polish reaches from a dense grid of
/// starts over the box, as |alpha_out| (rad): the independent reference.
std::vector<double> roots_by_multistart(double V, double pitch) {
  TrimOptions o;
  o.method = TrimMethod::kPaper;
  std::vector<double> found;
  // The paper method polishes from its global search; to enumerate roots
  // here, trim on narrowed alpha boxes: each box's smallest root is a root.
  for (const double limit : linspace(0.02, 1.5707963267948966, 80)) {
    o.alpha_limit_rad = limit;
    const TrimPoint p = trim_point(model::Vehicle{}, V, pitch, o, 7);
    if (p.status == TrimStatus::kTrimmed &&
        std::none_of(found.begin(), found.end(), [&](double a) { return std::abs(a - std::abs(p.alpha_out)) < 1e-6; }))
      found.push_back(std::abs(p.alpha_out));
  }
  std::sort(found.begin(), found.end());
  return found;
}

TEST(TrimDecided, StoresTheSmallestAlphaRootWhereSeveralExist) {
  struct Case {
    double V, pitch_deg;
  };
  // Near the stall edge (a deep-stall root beside two attached ones) and in
  // the shallow dive (two attached roots).
  for (const Case c : {Case{11.217, -71.304}, Case{20.609, -99.632}}) {
    SCOPED_TRACE("V " + std::to_string(c.V) + ", pitch " + std::to_string(c.pitch_deg));
    const double th = deg_to_rad(c.pitch_deg);
    const TrimPoint p = trim_point(model::Vehicle{}, c.V, th, TrimOptions{});
    ASSERT_EQ(p.status, TrimStatus::kTrimmed);
    const std::vector<double> reference = roots_by_multistart(c.V, th);
    ASSERT_FALSE(reference.empty());
    EXPECT_NEAR(std::abs(p.alpha_out), reference.front(), 1e-6);
    EXPECT_GE(p.roots, static_cast<int>(reference.size()));
    EXPECT_GE(p.roots, 2);
  }
  // The deep-stall root at 39.3 deg is not the one stored.
  const TrimPoint p = trim_point(model::Vehicle{}, 11.217, deg_to_rad(-71.304), TrimOptions{});
  EXPECT_EQ(p.roots, 3);
  EXPECT_LT(rad_to_deg(p.alpha_out), 15.0);
}

TEST(TrimDecided, FindsTheTrimInTheShallowDive) {
  const TrimPoint p = trim_point(model::Vehicle{}, 20.609, deg_to_rad(-99.632), TrimOptions{});
  EXPECT_EQ(p.status, TrimStatus::kTrimmed);
  EXPECT_LT(p.residual, TrimOptions{}.polish_tolerance);
}

TEST(TrimDecided, NoTrimCarriesItsSmallestResidual) {
  // V = 15, pitch = -30 does not trim; its best J (about 0.238) is a local
  // minimum of J: no start nearby does better.
  const model::Vehicle v;
  const double V = 15.0, th = deg_to_rad(-30);
  const TrimPoint p = trim_point(v, V, th, TrimOptions{});
  ASSERT_EQ(p.status, TrimStatus::kNoTrim);
  TrimOptions paper;
  paper.method = TrimMethod::kPaper;
  const TrimPoint q = trim_point(v, V, th, paper);
  EXPECT_LE(p.residual, q.residual * (1 + 1e-6));
  EXPECT_GT(p.residual, 0.1);
}

}  // namespace
}  // namespace tailsweep::engine
