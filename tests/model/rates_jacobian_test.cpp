// The hand-written derivatives of the aerodynamic loads and the rates
// against forward-mode AD of the templated model, over states that reach
// every branch: attached and stalled flow either way, reverse and zero
// flow, no thrust, thrust on and above the limit.
#include "tailsweep/model/rates_jacobian.hpp"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tailsweep/model/autodiff.hpp"
#include "tailsweep/model/splitmix.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::model {
namespace {

using Ad = Dual<kRatesInputs>;

struct Point {
  State<double> x;
  double thrust, de;
};

/// Hand-picked branch points, then random ones over the flight envelope.
std::vector<Point> points() {
  std::vector<Point> out = {
      {{3.0, -9.0, 0.4, 1.0, -2.0, deg_to_rad(-50.0)}, 5.0, deg_to_rad(7.0)},   // attached, slipstream
      {{6.0, -2.0, -0.3, 0.0, 0.0, deg_to_rad(-20.0)}, 2.0, deg_to_rad(-10.0)},  // stalled outside
      {{-4.0, -3.0, 0.2, 0.0, 0.0, deg_to_rad(10.0)}, 1.0, deg_to_rad(5.0)},     // negative alpha, stalled
      {{1.0, 5.0, 0.0, 0.0, 0.0, 0.0}, 3.0, 0.0},                                // reverse flow (climbing tail first)
      {{0.0, 0.0, 0.5, 0.0, 0.0, 0.0}, 4.0, deg_to_rad(3.0)},                    // hover at rest: no free stream
      {{2.0, -12.0, 0.1, 0.0, 0.0, deg_to_rad(-80.0)}, 0.0, deg_to_rad(-4.0)},   // no thrust
      {{1.0, -20.0, 0.0, 0.0, 0.0, deg_to_rad(-85.0)}, 30.0, 0.0},               // thrust above the limit
  };
  SplitMix64 rng{7};
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.unit(); };
  for (int k = 0; k < 200; ++k)
    out.push_back({{uniform(-8, 12), uniform(-22, 6), uniform(-2, 2), 0.0, 0.0, uniform(-3.2, 1.0)},
                   uniform(-1, 14), uniform(-0.5, 0.5)});
  return out;
}

TEST(RatesJacobian, MatchesForwardModeAutoDiffOfTheModel) {
  const Vehicle v;
  constexpr std::array<int, 4> kStateInput{kU, kW, kQ, kTheta};
  for (const Point& p : points()) {
    SCOPED_TRACE("u " + std::to_string(p.x[kU]) + " w " + std::to_string(p.x[kW]) + " T " + std::to_string(p.thrust));
    State<Ad> xa;
    for (int i = 0; i < kStateSize; ++i) xa[i] = Ad(p.x[i]);
    for (int k = 0; k < 4; ++k) xa[kStateInput[k]] = Ad(p.x[kStateInput[k]], kRatesInputs, k);
    const Ad thrust(p.thrust, kRatesInputs, kRatesThrust), de(p.de, kRatesInputs, kRatesElevon);
    const Ad limit = thrust_limit(v, Ad(-xa[kW]));
    const State<Ad> ad = state_rates(v, xa, thrust, de, limit);
    const RatesJacobian r =
        state_rates_jacobian(v, p.x, p.thrust, p.de, limit.value(), limit.derivatives()[kRatesW]);
    const State<double> plain = state_rates(v, p.x, p.thrust, p.de);
    for (int i = 0; i < kStateSize; ++i) {
      EXPECT_EQ(r.rates[i], plain[i]) << "rate " << i;  // the same expressions
      for (int k = 0; k < kRatesInputs; ++k) {
        // Both are exact: they differ by the rounding of their different sums.
        const double scale = 1.0 + ad[i].derivatives().cwiseAbs().maxCoeff();
        EXPECT_NEAR(r.d(i, k), ad[i].derivatives()[k], 1e-12 * scale) << "rate " << i << " wrt " << k;
      }
    }
    const AeroLoads<double> a = aero_loads(v, p.x[kU], p.x[kW], p.x[kQ], std::max(0.0, p.thrust), p.de);
    const AeroJacobian j = aero_loads_jacobian(v, p.x[kU], p.x[kW], p.x[kQ], std::max(0.0, p.thrust), p.de);
    EXPECT_EQ(j.loads.X_a, a.X_a);
    EXPECT_EQ(j.loads.Z_a, a.Z_a);
    EXPECT_EQ(j.loads.M_a + j.loads.M_q, a.M_a + a.M_q);
    EXPECT_EQ(j.loads.in.alpha, a.in.alpha);
  }
}

}  // namespace
}  // namespace tailsweep::model
