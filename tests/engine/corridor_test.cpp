// The corridor's interval ends: each agrees with a bisection on the trim
// decision itself to the stated tolerance, and ends that a bound limits
// have that bound active.
#include "tailsweep/engine/corridor.hpp"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::deg_to_rad;

bool trims(double V, double pitch) {
  return trim_point(model::Vehicle{}, V, pitch, TrimOptions{}).status == TrimStatus::kTrimmed;
}

/// The switch of trims(., pitch) between a (trims) and b (does not), by
/// bisection on the decision to 1e-7 m/s: the independent reference.
double bisect(double a, double b, double pitch) {
  EXPECT_TRUE(trims(a, pitch));
  EXPECT_FALSE(trims(b, pitch));
  while (std::abs(b - a) > 1e-7) {
    const double m = 0.5 * (a + b);
    (trims(m, pitch) ? a : b) = m;
  }
  return 0.5 * (a + b);
}

/// |dR/dV| (N per m/s, from the residuals r0, r1 at V -+ 1e-4 with x fixed)
/// less its projection on the Jacobian columns of the two variables not
/// at their bounds (the one nearest its bound is taken as pinned).
double constrained_rate(double V, double pitch, const TrimVariables& x, const std::array<double, 3>& r0,
                        const std::array<double, 3>& r1) {
  const TrimOptions o;
  const double y[3] = {x.alpha_out, x.elevon, x.throttle};
  const double half[3] = {o.alpha_limit_rad, o.elevon_limit_rad, 0.5};
  const double centre[3] = {0.0, 0.0, 0.5};
  int pinned = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(y[k] - centre[k]) / half[k] > std::abs(y[pinned] - centre[pinned]) / half[pinned]) pinned = k;
  std::array<double, 3> r;
  std::array<std::array<double, 3>, 3> jac;
  trim_residual_jacobian(model::Vehicle{}, V, pitch, x, r, jac);
  std::array<double, 3> d{(r1[0] - r0[0]) / 2e-4, (r1[1] - r0[1]) / 2e-4, (r1[2] - r0[2]) / 2e-4};
  std::vector<std::array<double, 3>> basis;  // Gram-Schmidt over the free columns
  for (int k = 0; k < 3; ++k) {
    if (k == pinned) continue;
    std::array<double, 3> e{jac[0][k], jac[1][k], jac[2][k]};
    for (const auto& b : basis) {
      const double dot = e[0] * b[0] + e[1] * b[1] + e[2] * b[2];
      for (int i = 0; i < 3; ++i) e[i] -= dot * b[i];
    }
    const double n = std::hypot(e[0], e[1], e[2]);
    for (double& c : e) c /= n;
    basis.push_back(e);
  }
  for (const auto& b : basis) {
    const double dot = d[0] * b[0] + d[1] * b[1] + d[2] * b[2];
    for (int i = 0; i < 3; ++i) d[i] -= dot * b[i];
  }
  return std::hypot(d[0], d[1], d[2]);
}

struct Case {
  double pitch_deg, inside, outside;
};

TEST(Corridor, IntervalEndsAgreeWithBisectionOnTheModel) {
  // Vertical climb top speed (thrust limit), level-flight ends, a 45 deg row.
  for (const Case c : {Case{0, 11.0, 13.0}, Case{-90, 12.0, 10.0}, Case{-90, 23.0, 25.5}, Case{-45, 10.0, 20.0},
                       Case{-45, 10.0, 4.0}}) {
    SCOPED_TRACE("pitch " + std::to_string(c.pitch_deg) + ", from " + std::to_string(c.inside));
    const double th = deg_to_rad(c.pitch_deg);
    const TrimPoint p = trim_point(model::Vehicle{}, c.inside, th, TrimOptions{});
    ASSERT_EQ(p.status, TrimStatus::kTrimmed);
    const double end = interval_end(model::Vehicle{}, TrimOptions{}, th, c.inside,
                                    trim_variables(model::Vehicle{}, c.inside, p), c.outside);
    // The decision counts |R| < sqrt(polish_tolerance) as a trim, so its
    // switch lies beyond the exact end by up to that residual over the rate
    // at which the smallest |R| grows with airspeed there: the part of
    // dR/dV that the two free variables cannot take up.
    const double near = end + (c.inside < c.outside ? -1e-5 : 1e-5);
    const TrimVariables x = trim_variables(model::Vehicle{}, near, trim_point(model::Vehicle{}, near, th, TrimOptions{}));
    const auto r0 = trim_residual(model::Vehicle{}, end - 1e-4, th, x);
    const auto r1 = trim_residual(model::Vehicle{}, end + 1e-4, th, x);
    const double blur = std::sqrt(TrimOptions{}.polish_tolerance) / constrained_rate(end, th, x, r0, r1);
    EXPECT_NEAR(end, bisect(c.inside, c.outside, th), kCorridorTolerance + blur);
  }
}

TEST(Corridor, TheVerticalClimbEndsAtFullThrust) {
  const double inside = 11.0;
  const TrimPoint p = trim_point(model::Vehicle{}, inside, 0.0, TrimOptions{});
  const double end = interval_end(model::Vehicle{}, TrimOptions{}, 0.0, inside,
                                  trim_variables(model::Vehicle{}, inside, p), 13.0);
  // Just below the end the trim needs nearly all the thrust there is.
  const TrimPoint q = trim_point(model::Vehicle{}, end - 1e-5, 0.0, TrimOptions{});
  ASSERT_EQ(q.status, TrimStatus::kTrimmed);
  EXPECT_GT(trim_variables(model::Vehicle{}, end - 1e-5, q).throttle, 1.0 - 1e-4);
  EXPECT_GT(end, 11.8);  // docs/model.md 8: about 12.3 m/s
  EXPECT_LT(end, 12.8);
}

TEST(Corridor, RowIntervalsKeepRunsThatReachTheAxisEnds) {
  const std::vector<double> airspeed{10.0, 15.0, 20.0};
  const double th = deg_to_rad(-90);
  std::vector<TrimVariables> roots;
  for (const double V : airspeed) roots.push_back(trim_variables(model::Vehicle{}, V, trim_point(model::Vehicle{}, V, th, TrimOptions{})));
  const std::vector<std::uint8_t> trimmed{0, 1, 1};
  const auto rows = row_intervals(model::Vehicle{}, TrimOptions{}, th, airspeed, trimmed, roots);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_GT(rows[0].lo, 10.0);
  EXPECT_LT(rows[0].lo, 15.0);
  EXPECT_EQ(rows[0].hi, 20.0);  // the last airspeed of the axis trims: the interval ends there
}

TEST(Corridor, ProbesOnKeptCurvesFindTheEndsOfFreshTraces) {
  // Rows of 0.05 deg from -35 to -31 deg on a 1 m/s grid: the low-speed
  // ends near 6 to 7 m/s are folds past which another root trims from
  // -34.3 to -31.5 deg, so the probes there decide which interval it is.
  std::vector<double> airspeed;
  for (int k = 0; k <= 26; ++k) airspeed.push_back(k);
  std::vector<double> pitch;
  for (int k = 0; k <= 80; ++k) pitch.push_back(deg_to_rad(-35.0 + 0.05 * k));
  const TrimOptions o;
  std::vector<std::vector<TrimPoint>> columns;
  for (const double V : airspeed) columns.push_back(trim_airspeed_column(model::Vehicle{}, V, pitch, o));
  ProbeCurves probes;
  for (std::size_t p = 0; p < pitch.size(); ++p) {
    SCOPED_TRACE("pitch " + std::to_string(-35.0 + 0.05 * static_cast<double>(p)) + " deg");
    std::vector<std::uint8_t> trimmed;
    std::vector<TrimVariables> roots;
    for (std::size_t a = 0; a < airspeed.size(); ++a) {
      trimmed.push_back(columns[a][p].status == TrimStatus::kTrimmed);
      roots.push_back(trim_variables(model::Vehicle{}, airspeed[a], columns[a][p]));
    }
    const auto fresh = row_intervals(model::Vehicle{}, o, pitch[p], airspeed, trimmed, roots);
    const auto kept = row_intervals(model::Vehicle{}, o, pitch[p], airspeed, trimmed, roots, nullptr, &probes);
    ASSERT_EQ(kept.size(), fresh.size());
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      // A root found past a fold from another seed polishes to the same
      // trim within the polish tolerance: its end agrees to the end tolerance.
      EXPECT_NEAR(kept[k].lo, fresh[k].lo, kCorridorTolerance);
      EXPECT_NEAR(kept[k].hi, fresh[k].hi, kCorridorTolerance);
    }
  }
}

}  // namespace
}  // namespace tailsweep::engine
