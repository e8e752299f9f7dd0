// A static job's wall-time limit: the pitches it does not reach are marked
// time_limit, every other point is what the unlimited job gives (so a
// result never depends on the machine's speed); and the boundary-only
// classification skips only the residuals of points far from a trim.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

std::vector<double> pitches(int n) {
  std::vector<double> p;
  for (int i = 0; i < n; ++i) p.push_back(model::deg_to_rad(-100 + 110.0 * i / (n - 1)));
  return p;
}

/// Same point: same status and, bit for bit, the same values (NaN equal).
void expect_same(const TrimPoint& a, const TrimPoint& b) {
  EXPECT_EQ(a.status, b.status);
  for (auto f : {&TrimPoint::alpha_out, &TrimPoint::elevon, &TrimPoint::thrust, &TrimPoint::residual}) {
    if (std::isnan(a.*f)) EXPECT_TRUE(std::isnan(b.*f));
    else EXPECT_EQ(a.*f, b.*f);
  }
  EXPECT_EQ(a.roots, b.roots);
}

TEST(TrimTimeLimit, APassedLimitMarksEveryPitchTimeLimit) {
  TrimOptions o;
  o.time_limit_s = 1e-12;  // passed before the first pitch is checked
  for (TrimMethod m : {TrimMethod::kFast, TrimMethod::kPaper}) {
    o.method = m;
    for (const TrimPoint& p : trim_airspeed_column(model::Vehicle{}, 12.0, pitches(5), o)) {
      EXPECT_EQ(p.status, TrimStatus::kTimeLimit);
      EXPECT_TRUE(std::isnan(p.residual));
      EXPECT_EQ(p.roots, 0);
    }
  }
}

TEST(TrimTimeLimit, AColumnCutShortKeepsTheAnswersOfThePitchesItReached) {
  // Wherever the limit falls (it depends on the machine), every point is
  // either the unlimited answer or time_limit, and time_limit points come last.
  TrimOptions o;
  o.method = TrimMethod::kPaper;  // slow enough per point for the limit to fall inside the column
  const std::vector<double> pitch = pitches(40);
  const std::vector<TrimPoint> full = trim_airspeed_column(model::Vehicle{}, 14.0, pitch, o, 0);
  o.time_limit_s = 0.02;
  const std::vector<TrimPoint> cut = trim_airspeed_column(model::Vehicle{}, 14.0, pitch, o, 0);
  ASSERT_EQ(cut.size(), full.size());
  bool late = false;
  for (std::size_t i = 0; i < cut.size(); ++i) {
    late = late || cut[i].status == TrimStatus::kTimeLimit;
    if (late) EXPECT_EQ(cut[i].status, TrimStatus::kTimeLimit) << "pitch " << i;
    else expect_same(cut[i], full[i]);
  }
}

TEST(TrimTimeLimit, WithoutNoTrimResidualsOnlyFarNoTrimResidualsChange) {
  TrimOptions o;
  const std::vector<double> pitch = pitches(111);
  for (double airspeed : {0.0, 6.0, 12.0, 20.6, 26.0}) {
    o.no_trim_residual = true;
    const std::vector<TrimPoint> full = trim_airspeed_column(model::Vehicle{}, airspeed, pitch, o);
    o.no_trim_residual = false;
    const std::vector<TrimPoint> lean = trim_airspeed_column(model::Vehicle{}, airspeed, pitch, o);
    for (std::size_t i = 0; i < pitch.size(); ++i) {
      SCOPED_TRACE(testing::Message() << "V " << airspeed << " m/s, pitch " << model::rad_to_deg(pitch[i]));
      EXPECT_EQ(lean[i].status, full[i].status);
      if (lean[i].status == TrimStatus::kTrimmed || !std::isnan(lean[i].residual)) expect_same(lean[i], full[i]);
      else EXPECT_GT(full[i].residual, o.polish_tolerance);  // skipped only where no trim is near
    }
  }
}

}  // namespace
}  // namespace tailsweep::engine
