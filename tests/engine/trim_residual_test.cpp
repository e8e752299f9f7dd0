// The trim residual and its exact Jacobian.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::deg_to_rad;

TEST(TrimResidual, AutoDiffJacobianMatchesCentralDifferences) {
  const model::Vehicle v;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  for (int c = 0; c < 200; ++c) {
    const double V = 0.5 + 25.0 * U(rng);
    const double th = deg_to_rad(-100 + 110 * U(rng));
    // Keep away from the kinks of |alpha|_s, the thrust cap and the stall
    // exponent clip by drawing inside the box's interior.
    const TrimVariables x{deg_to_rad(-85 + 170 * U(rng)), deg_to_rad(-24 + 48 * U(rng)), 0.02 + 0.96 * U(rng)};
    std::array<double, 3> r;
    std::array<std::array<double, 3>, 3> J;
    trim_residual_jacobian(v, V, th, x, r, J);
    const std::array<double, 3> r0 = trim_residual(v, V, th, x);
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(r[i], r0[i]);
    // Central differences with h = 1e-6: truncation ~ h^2 |R'''| and
    // round-off ~ 1e-16 |R| / h, both well under the 1e-6 relative tolerance.
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      TrimVariables xp = x, xm = x;
      double* pp = k == 0 ? &xp.alpha_out : (k == 1 ? &xp.elevon : &xp.throttle);
      double* pm = k == 0 ? &xm.alpha_out : (k == 1 ? &xm.elevon : &xm.throttle);
      *pp += h;
      *pm -= h;
      const auto rp = trim_residual(v, V, th, xp);
      const auto rm = trim_residual(v, V, th, xm);
      const double u_a = V * std::cos(x.alpha_out);
      // The thrust cap switches at about 5.2 m/s inflow: skip draws on the kink.
      if (std::abs(u_a - 5.17) < 0.05) continue;
      for (int i = 0; i < 3; ++i) {
        const double fd = (rp[i] - rm[i]) / (2 * h);
        EXPECT_NEAR(J[i][k], fd, 1e-6 * (1 + std::abs(fd))) << "dR" << i << "/dx" << k << " V=" << V;
      }
    }
  }
}

TEST(TrimResidual, IsIndependentOfAlphaAtRest) {
  const model::Vehicle v;
  const auto a = trim_residual(v, 0.0, 0.1, {0.0, 0.05, 0.6});
  const auto b = trim_residual(v, 0.0, 0.1, {1.2, 0.05, 0.6});
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(a[i], b[i]);
}

}  // namespace
}  // namespace tailsweep::engine
