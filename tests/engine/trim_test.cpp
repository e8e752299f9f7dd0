// Static trims: hand-derived balances, the independent trim vectors, the
// classification rule and the bounds of every returned trim.
#include "tailsweep/engine/trim.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tailsweep/model/aerodynamics.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::deg_to_rad;
using model::kGravity;

/// CD at zero incidence from the coefficient formula: sigma(0) with
/// e1 = e2 = exp(M_s alpha_0), |0|_s = eps = 1e-3.
double drag_at_zero_alpha(const model::Vehicle& v) {
  const double e = std::exp(v.M_s * v.alpha_0);
  const double sigma = 1.0 - (e / (1 + e)) * (e / (1 + e));
  return (1.0 - sigma) * (v.CD0 + v.CDa * 1e-3);
}

/// Axial climb at speed V (alpha = 0, de = 0): the slipstream speed is
/// sqrt(V^2 + T/(rho A)) from momentum theory (k_w = 1), so
/// T = W + rho/2 CD(0) [S_out V^2 + S_in (V^2 + T/(rho A))], linear in T.
double axial_climb_thrust(const model::Vehicle& v, double V) {
  const double A = std::numbers::pi * v.D * v.D / 4;
  const double cd = drag_at_zero_alpha(v);
  const double W = v.m * kGravity;
  return (W + 0.5 * v.rho * cd * v.S * V * V) / (1.0 - v.f_in * v.S * cd / (2 * A));
}

TEST(Trim, HoverNeedsZeroElevonAndWeightPlusWashedWingDrag) {
  const model::Vehicle v;
  const TrimPoint p = trim_point(v, 0.0, 0.0, TrimOptions{});
  ASSERT_EQ(p.status, TrimStatus::kTrimmed);
  EXPECT_NEAR(p.elevon, 0.0, 1e-9);
  const double expected = axial_climb_thrust(v, 0.0);
  EXPECT_NEAR(p.thrust, expected, 1e-6);
  // The washed wing's drag is about 1.5 percent of the weight (model.md 5).
  EXPECT_NEAR(expected / (v.m * kGravity) - 1.0, 0.015, 0.002);
}

TEST(Trim, VerticalClimbBalancesWeightPlusDrag) {
  const model::Vehicle v;
  for (double V : {3.0, 8.0, 11.0}) {
    SCOPED_TRACE("V = " + std::to_string(V));
    const TrimPoint p = trim_point(v, V, 0.0, TrimOptions{});
    ASSERT_EQ(p.status, TrimStatus::kTrimmed);
    EXPECT_NEAR(p.alpha_out, 0.0, 1e-7);
    EXPECT_NEAR(p.elevon, 0.0, 1e-7);
    // |R| <= 1e-6 N at J < 1e-12, and dR/dT ~ 1: thrust to about 1e-6 N.
    EXPECT_NEAR(p.thrust, axial_climb_thrust(v, V), 1e-5);
    EXPECT_NEAR(p.flight_path, std::numbers::pi / 2, 1e-7);
  }
}

TEST(Trim, LevelFlightLiftBalancesWeightAcrossTheFlightPath) {
  // Across the free stream: L_out + L_in cos(d) - D_in sin(d) + T sin(a) = W cos(gamma),
  // d = alpha_out - alpha_in, gamma = theta + 90 deg - alpha_out.
  const model::Vehicle v;
  const double W = v.m * kGravity;
  const double A = std::numbers::pi * v.D * v.D / 4;
  for (double V : {12.0, 16.0, 22.0}) {
    SCOPED_TRACE("V = " + std::to_string(V));
    const double th = deg_to_rad(-90);
    const TrimPoint p = trim_point(v, V, th, TrimOptions{});
    ASSERT_EQ(p.status, TrimStatus::kTrimmed);
    const double a = p.alpha_out;
    const double u_a = V * std::cos(a);
    const double v_i = -u_a / 2 + std::sqrt(u_a * u_a / 4 + p.thrust / 2 / (2 * v.rho * A));
    const double u_in = u_a + 2 * v.k_w * v_i, w_in = V * std::sin(a);
    const double a_in = std::atan2(w_in, u_in);
    EXPECT_NEAR(a_in, p.alpha_in, 1e-12);
    const auto lift = [&](double alpha, double V2, double S) {
      const double sig = model::stall_blend(v, alpha);
      return 0.5 * v.rho * V2 * S * (model::lift_coefficient_clean(v, alpha, sig) + v.CLde * p.elevon);
    };
    const double S_in = v.f_in * v.S, S_out = v.S - S_in;
    const double V_in2 = u_in * u_in + w_in * w_in;
    const double D_in = 0.5 * v.rho * V_in2 * S_in * model::drag_coefficient(v, a_in, model::stall_blend(v, a_in));
    const double d = a - a_in;
    const double across = lift(a, V * V, S_out) + lift(a_in, V_in2, S_in) * std::cos(d) - D_in * std::sin(d) +
                          p.thrust * std::sin(a);
    EXPECT_NEAR(across, W * std::cos(p.flight_path), 1e-5);
    EXPECT_NEAR(p.flight_path, -a, 1e-12);
    EXPECT_GT(lift(a, V * V, S_out), 0.0);
  }
}

TEST(Trim, ReproducesIndependentTrimVectors) {
  const model::Vehicle v;
  std::ifstream in(TAILSWEEP_TEST_DATA "/model-vectors.json");
  const auto vectors = nlohmann::json::parse(in)["trims"];
  ASSERT_FALSE(vectors.empty());
  for (const auto& c : vectors) {
    const double V = c["airspeed"], th = deg_to_rad(c["pitch_deg"].get<double>());
    SCOPED_TRACE("V = " + std::to_string(V) + ", pitch = " + c["pitch_deg"].dump());
    const TrimPoint p = trim_point(v, V, th, TrimOptions{});
    EXPECT_EQ(p.status == TrimStatus::kTrimmed, c["trimmed"].get<bool>());
    if (c["trimmed"].get<bool>()) {
      // The vectors hold the attached-flow root; ours follows the same rule.
      EXPECT_NEAR(model::rad_to_deg(p.alpha_out), c["alpha_out_deg"].get<double>(), 1e-5);
      EXPECT_NEAR(p.thrust, c["thrust_N"].get<double>(), 1e-5);
    } else {
      // Both found the same best residual of an infeasible point.
      EXPECT_NEAR(p.residual, c["J"].get<double>(), 1e-3 * c["J"].get<double>());
    }
  }
}

TEST(Trim, PaperMethodClassifiesByThePaperThresholds) {
  const model::Vehicle v;
  // V = 15, pitch = -30: best J is about 0.238.
  TrimOptions o;
  o.method = TrimMethod::kPaper;
  const TrimPoint none = trim_point(v, 15.0, deg_to_rad(-30), o);
  EXPECT_EQ(none.status, TrimStatus::kNoTrim);
  EXPECT_GT(none.residual, o.no_trim_threshold);
  EXPECT_TRUE(std::isnan(none.thrust));
  o.no_trim_threshold = 1.0;  // now between the thresholds: retried, then undecided
  o.max_tries = 4;
  const TrimPoint between = trim_point(v, 15.0, deg_to_rad(-30), o);
  EXPECT_EQ(between.status, TrimStatus::kUndecided);
  EXPECT_GT(between.residual, o.trim_threshold);
  EXPECT_LT(between.residual, o.no_trim_threshold);
}

TEST(Trim, FastMethodDecidesWhateverTheThresholds) {
  // The same point: the trim curve does not reach it, so it is no trim
  // even where its J lies between the paper's thresholds.
  TrimOptions o;
  o.no_trim_threshold = 1.0;
  const TrimPoint p = trim_point(model::Vehicle{}, 15.0, deg_to_rad(-30), o);
  EXPECT_EQ(p.status, TrimStatus::kNoTrim);
  EXPECT_LT(p.residual, o.no_trim_threshold);
  EXPECT_EQ(p.roots, 0);
}

TEST(Trim, EveryReturnedTrimIsPolishedAndInsideItsBounds) {
  const model::Vehicle v;
  const TrimOptions o;
  std::vector<double> pitch;
  for (int i = 0; i < 45; ++i) pitch.push_back(deg_to_rad(-100 + 110.0 * i / 44));
  int trimmed = 0;
  for (int a = 0; a < 40; ++a) {
    const double V = 26.0 * a / 39;
    for (const TrimPoint& p : trim_airspeed_column(v, V, pitch, o)) {
      if (p.status != TrimStatus::kTrimmed) continue;
      ++trimmed;
      EXPECT_LT(p.residual, o.polish_tolerance);
      EXPECT_LE(std::abs(p.alpha_out), o.alpha_limit_rad);
      EXPECT_LE(std::abs(p.elevon), o.elevon_limit_rad);
      EXPECT_GE(p.thrust, 0.0);
      EXPECT_LE(p.thrust, model::thrust_limit(v, V * std::cos(p.alpha_out)) * (1 + 1e-12));
    }
  }
  EXPECT_GT(trimmed, 300);  // the envelope covers roughly 40 percent of the grid
}

TEST(TrimOptions, ValidateNamesTheViolatedOption) {
  TrimOptions o;
  EXPECT_EQ(o.validate(), "");
  o.max_tries = 0;
  EXPECT_NE(o.validate().find("trim.max_tries = 0"), std::string::npos);
  o = {};
  o.no_trim_threshold = 1e-9;
  EXPECT_NE(o.validate().find("trim.no_trim_threshold"), std::string::npos);
}

}  // namespace
}  // namespace tailsweep::engine
