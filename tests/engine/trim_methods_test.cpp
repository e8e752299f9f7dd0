// The `paper` and `fast` methods classify alike away from the boundary,
// and the paper method is reproducible from its seed.
#include <cmath>

#include <gtest/gtest.h>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

constexpr int kN = 12;

std::vector<std::vector<TrimPoint>> grid(TrimMethod m) {
  TrimOptions o;
  o.method = m;
  std::vector<double> pitch;
  for (int i = 0; i < kN; ++i) pitch.push_back(model::deg_to_rad(-100 + 110.0 * i / (kN - 1)));
  std::vector<std::vector<TrimPoint>> g;
  for (int a = 0; a < kN; ++a)
    g.push_back(trim_airspeed_column(model::Vehicle{}, 26.0 * a / (kN - 1), pitch, o, a * kN));
  return g;
}

bool trimmed(const std::vector<std::vector<TrimPoint>>& g, int a, int p) {
  return g[a][p].status == TrimStatus::kTrimmed;
}

/// True if a 4-neighbour of (a, p) differs in classification.
bool on_boundary(const std::vector<std::vector<TrimPoint>>& g, int a, int p) {
  const int da[] = {1, -1, 0, 0}, dp[] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int b = a + da[k], q = p + dp[k];
    if (b >= 0 && b < kN && q >= 0 && q < kN && trimmed(g, b, q) != trimmed(g, a, p)) return true;
  }
  return false;
}

TEST(TrimMethods, PaperAndFastDifferOnlyNextToTheBoundary) {
  const auto fast = grid(TrimMethod::kFast);
  const auto paper = grid(TrimMethod::kPaper);
  int both = 0;
  for (int a = 0; a < kN; ++a)
    for (int p = 0; p < kN; ++p) {
      if (trimmed(fast, a, p) && trimmed(paper, a, p)) {
        ++both;
        // Same root rule: the same root where both trim.
        EXPECT_NEAR(fast[a][p].alpha_out, paper[a][p].alpha_out, 1e-6) << a << "," << p;
      }
      if (trimmed(fast, a, p) != trimmed(paper, a, p)) {
        EXPECT_TRUE(on_boundary(fast, a, p) || on_boundary(paper, a, p)) << "airspeed " << a << ", pitch " << p;
      }
      if (trimmed(paper, a, p)) {
        EXPECT_LT(paper[a][p].residual, 1e-12);
      }
    }
  EXPECT_GT(both, kN * kN / 5);
}

TEST(TrimMethods, PaperMethodIsReproducibleFromItsSeed) {
  TrimOptions o;
  o.method = TrimMethod::kPaper;
  o.seed = 42;
  const double th = model::deg_to_rad(-60);
  const TrimPoint a = trim_point(model::Vehicle{}, 12.0, th, o, 1234);
  const TrimPoint b = trim_point(model::Vehicle{}, 12.0, th, o, 1234);
  EXPECT_EQ(a.status, TrimStatus::kTrimmed);
  EXPECT_EQ(a.alpha_out, b.alpha_out);
  EXPECT_EQ(a.thrust, b.thrust);
  EXPECT_EQ(a.iterations, b.iterations);
}

}  // namespace
}  // namespace tailsweep::engine
