// Rigid-body rates against the independent test vectors of docs/model.md.
#include "tailsweep/model/dynamics.hpp"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "tailsweep/model/autodiff.hpp"

#include "tailsweep/model/units.hpp"

namespace tailsweep::model {
namespace {

nlohmann::json load_vectors() {
  std::ifstream in(TAILSWEEP_TEST_DATA "/model-vectors.json");
  return nlohmann::json::parse(in);
}

TEST(Dynamics, ReproducesIndependentRatesToRoundOff) {
  const Vehicle v;
  const auto vectors = load_vectors();
  ASSERT_FALSE(vectors["dynamics"].empty());
  int index = 0;
  for (const auto& c : vectors["dynamics"]) {
    SCOPED_TRACE("dynamics vector " + std::to_string(index++));
    State<double> x;
    for (int i = 0; i < kStateSize; ++i) x[i] = c["state_u_w_q_x_z_theta"][i].get<double>();
    x[kTheta] = deg_to_rad(x[kTheta]);
    const double thrust = c["thrust_N"];
    const double de = deg_to_rad(c["elevon_deg"].get<double>());
    EXPECT_NEAR(thrust_limit(v, -x[kW]), c["thrust_limit_N"].get<double>(), 1e-9);
    const State<double> d = state_rates(v, x, thrust, de);
    const char* names[kStateSize] = {"u_dot", "w_dot", "q_dot", "x_dot", "z_dot", "theta_dot"};
    for (int i = 0; i < kStateSize; ++i) EXPECT_NEAR(d[i], c[names[i]].get<double>(), 1e-9) << names[i];
    // The vectors' alpha_in is a diagnostic of the commanded thrust even where
    // the rates use the clipped one (vectors 7 and 9 command above the limit).
    const AeroLoads<double> a = aero_loads(v, x[kU], x[kW], x[kQ], thrust, de);
    EXPECT_NEAR(rad_to_deg(a.in.alpha), c["alpha_in_deg"].get<double>(), 1e-9);
    EXPECT_NEAR(rad_to_deg(a.out.alpha), c["alpha_out_deg"].get<double>(), 1e-9);
  }
}

TEST(Dynamics, AutoDiffRatesMatchDoubleRatesAndCentralDifferences) {
  using Ad = Dual<8>;
  const Vehicle v;
  const State<double> x0{3.0, -9.0, 0.4, 1.0, -2.0, deg_to_rad(-50.0)};
  const double thrust = 5.0, de = deg_to_rad(7.0);
  State<Ad> xa;
  for (int i = 0; i < kStateSize; ++i) xa[i] = Ad(x0[i], 8, i);
  const State<Ad> da = state_rates(v, xa, Ad(thrust, 8, 6), Ad(de, 8, 7));
  const State<double> d = state_rates(v, x0, thrust, de);
  for (int i = 0; i < kStateSize; ++i) {
    EXPECT_DOUBLE_EQ(da[i].value(), d[i]);
    for (int k = 0; k < 8; ++k) {
      // Central difference with step h: truncation ~ h^2 f''' / 6, round-off
      // ~ eps |f| / h; h = 1e-5 keeps both below 1e-6 for these O(10) rates.
      const double h = 1e-5;
      State<double> xp = x0, xm = x0;
      double tp = thrust, tm = thrust, ep = de, em = de;
      if (k < 6) { xp[k] += h; xm[k] -= h; }
      else if (k == 6) { tp += h; tm -= h; }
      else { ep += h; em -= h; }
      const double fd = (state_rates(v, xp, tp, ep)[i] - state_rates(v, xm, tm, em)[i]) / (2 * h);
      EXPECT_NEAR(da[i].derivatives()[k], fd, 1e-6 * (1.0 + std::abs(fd))) << "rate " << i << " wrt " << k;
    }
  }
}

TEST(Dynamics, ThrustAboveTheLimitIsClipped) {
  const Vehicle v;
  const State<double> x{0.0, -20.0, 0.0, 0.0, 0.0, deg_to_rad(-90.0)};
  const double limit = thrust_limit(v, 20.0);
  ASSERT_GT(limit, 0.0);
  const State<double> at_limit = state_rates(v, x, limit, 0.0);
  const State<double> above = state_rates(v, x, 3.0 * limit, 0.0);
  for (int i = 0; i < kStateSize; ++i) EXPECT_DOUBLE_EQ(at_limit[i], above[i]);
}

TEST(Propulsion, ThrustLimitFallsWithInflowAndIsCappedAtRest) {
  const Vehicle v;
  EXPECT_DOUBLE_EQ(thrust_limit(v, 0.0), 2.0 * v.T_cap);
  EXPECT_DOUBLE_EQ(thrust_limit(v, -3.0), 2.0 * v.T_cap);
  EXPECT_DOUBLE_EQ(thrust_limit(v, v.V_zero), 0.0);
  EXPECT_DOUBLE_EQ(thrust_limit(v, v.V_zero + 5.0), 0.0);
  EXPECT_LT(thrust_limit(v, 20.0), thrust_limit(v, 10.0));
}

// The floor stands in for the limit where a thrust lies below it, so it
// must never exceed the limit, and it is of use only if it is close: over
// exponents from below 1 to above 2 and inflows across the whole fall-off.
TEST(Propulsion, ThrustLimitFloorLiesBelowTheLimitAndCloseToIt) {
  for (const double p : {0.7, 1.0, 1.3, 1.7, 2.0, 2.6}) {
    Vehicle v;
    v.p_T = p;
    for (int i = -10; i <= 1200; ++i) {
      const double u_a = v.V_zero * i / 1000.0;
      const double floor = thrust_limit_floor(v, u_a), limit = thrust_limit(v, u_a);
      EXPECT_GE(floor, 0.0);
      EXPECT_LE(floor, limit) << "p_T " << p << ", u_a " << u_a;
      // At p_T = 1 the bound is the limit itself less its margin.
      if (p == 1.0) {
        EXPECT_NEAR(floor, limit, 3e-9 * v.T_static) << "u_a " << u_a;
      }
    }
  }
  // At rest the floor is the static limit, exactly.
  const Vehicle v;
  EXPECT_EQ(thrust_limit_floor(v, 0.0), thrust_limit(v, 0.0));
  EXPECT_EQ(thrust_limit_floor(v, -2.0), thrust_limit(v, -2.0));
}

}  // namespace
}  // namespace tailsweep::model
