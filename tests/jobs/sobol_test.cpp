// Sobol indices: Saltelli's sample design and Jansen's estimators on models
// with known indices, failed designs left out and counted, the spec checks.
#include "tailsweep/jobs/sobol_indices.hpp"

#include <cmath>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

#include "tailsweep/jobs/designs.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace tailsweep::jobs {
namespace {

using Json = nlohmann::ordered_json;

/// A Saltelli design of `n` rows over `k` ranges [lo, hi) (any k parameter
/// symbols: the estimator sees the values only).
DesignTable saltelli(std::size_t n, std::size_t k, SamplingMethod base, double lo, double hi) {
  SaltelliDesigns g;
  g.base.method = base;
  g.base.samples = n;
  g.base.seed = 11;
  const char* symbols[] = {"m", "CDa", "CLa", "Cmq", "D"};
  for (std::size_t i = 0; i < k; ++i) g.base.ranges.push_back({model::find_parameter(symbols[i]), lo, hi});
  return g.generate(model::Vehicle{});
}

/// f at every design of `t`, f taking one design's parameter values.
template <class F>
std::vector<double> evaluate(const DesignTable& t, F f) {
  std::vector<double> y(t.count), x(t.parameters.size());
  for (std::size_t d = 0; d < t.count; ++d) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = t.values[i][d];
    y[d] = f(x);
  }
  return y;
}

/// E[(sum_j w_j c_j)^4] of independent c_j with E c = 0, E c^2 = m2, E c^4 = m4.
double fourth_moment(const std::vector<double>& w, double m2, double m4) {
  double sum = 0;
  for (std::size_t j = 0; j < w.size(); ++j) {
    sum += std::pow(w[j], 4) * m4;
    for (std::size_t l = 0; l < w.size(); ++l)
      if (l != j) sum += 3 * w[j] * w[j] * w[l] * w[l] * m2 * m2;
  }
  return sum;
}

TEST(SaltelliDesign, HoldsAAndBAndEveryAWithOneColumnOfB) {
  const std::size_t n = 8, k = 3;
  const DesignTable t = saltelli(n, k, SamplingMethod::kSobol, 0, 1);
  ASSERT_EQ(t.count, n * (k + 2));
  EXPECT_EQ(t.saltelli_rows, n);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double a = t.values[i][j], b = t.values[i][n + j];
      EXPECT_NE(a, b);  // A and B are different draws
      for (std::size_t m = 0; m < k; ++m) EXPECT_EQ(t.values[i][(2 + m) * n + j], m == i ? b : a);
    }
}

// f = sum a_i x_i with x_i uniform on [0, 1): S_i = S_Ti = a_i^2 / sum a^2.
// Tolerances: five standard errors of each estimator's sums over m rows,
// from the moments of the uniform differences d = x' - x (E d^2 = 1/6,
// E d^4 = 1/15) and centred values (1/12, 1/80).
TEST(SobolIndices, ApportionALinearModelByItsSquaredWeights) {
  const std::vector<double> a{1.0, 2.0, 3.0};
  const std::size_t n = 1024, k = a.size();
  const DesignTable t = saltelli(n, k, SamplingMethod::kSobol, 0, 1);
  const std::vector<double> y = evaluate(t, [&](const std::vector<double>& x) {
    return std::inner_product(a.begin(), a.end(), x.begin(), 0.0);
  });
  const SobolEstimate e = sobol_indices(y, n, k, {.seed = 3});
  ASSERT_EQ(e.rows_used, n);
  EXPECT_EQ(e.failed_designs, 0u);
  double sum_a2 = 0;
  for (double w : a) sum_a2 += w * w;
  const double v = sum_a2 / 12, m = static_cast<double>(n);
  const double se_v = std::sqrt((fourth_moment(a, 1.0 / 12, 1.0 / 80) - v * v) / (2 * m));
  for (std::size_t i = 0; i < k; ++i) {
    const double s = a[i] * a[i] / sum_a2;
    const double se_total = a[i] * a[i] * std::sqrt(1.0 / 15 - 1.0 / 36) / (2 * std::sqrt(m)) / v + s * se_v / v;
    std::vector<double> others;
    for (std::size_t j = 0; j < k; ++j)
      if (j != i) others.push_back(a[j]);
    const double e2 = (sum_a2 - a[i] * a[i]) / 6;
    const double se_first =
        std::sqrt(fourth_moment(others, 1.0 / 6, 1.0 / 15) - e2 * e2) / (2 * std::sqrt(m)) / v + (1 + s) * se_v / v;
    EXPECT_NEAR(e.first[i], s, 5 * se_first) << "parameter " << i;
    EXPECT_NEAR(e.total[i], s, 5 * se_total) << "parameter " << i;
    EXPECT_LE(e.first_ci[2 * i], e.first[i]);
    EXPECT_GE(e.first_ci[2 * i + 1], e.first[i]);
    EXPECT_LE(e.total_ci[2 * i], e.total[i]);
    EXPECT_GE(e.total_ci[2 * i + 1], e.total[i]);
  }
}

// Ishigami (a = 7, b = 0.1, x on [-pi, pi)): S = (0.314, 0.442, 0),
// S_T = (0.558, 0.442, 0.244) analytically; each estimate within four of its
// bootstrap standard errors ((upper - lower) / (2 x 1.96) of the 95 % interval).
TEST(SobolIndices, RecoverTheIshigamiIndicesWithinTheirBootstrapErrors) {
  constexpr double pi = std::numbers::pi, a = 7, b = 0.1;
  const double v1 = 0.5 * std::pow(1 + b * std::pow(pi, 4) / 5, 2), v2 = a * a / 8;
  const double v13 = b * b * std::pow(pi, 8) * (1.0 / 18 - 1.0 / 50);
  const double v = v1 + v2 + v13;
  const std::vector<double> first{v1 / v, v2 / v, 0}, total{(v1 + v13) / v, v2 / v, v13 / v};
  const std::size_t n = 4096, k = 3;
  const DesignTable t = saltelli(n, k, SamplingMethod::kLatinHypercube, -pi, pi);
  const std::vector<double> y = evaluate(t, [&](const std::vector<double>& x) {
    return std::sin(x[0]) + a * std::pow(std::sin(x[1]), 2) + b * std::pow(x[2], 4) * std::sin(x[0]);
  });
  const SobolEstimate e = sobol_indices(y, n, k, {.seed = 5});
  for (std::size_t i = 0; i < k; ++i) {
    const double se_first = (e.first_ci[2 * i + 1] - e.first_ci[2 * i]) / (2 * 1.96);
    const double se_total = (e.total_ci[2 * i + 1] - e.total_ci[2 * i]) / (2 * 1.96);
    EXPECT_GT(se_first, 0);
    EXPECT_NEAR(e.first[i], first[i], 4 * se_first) << "parameter " << i;
    EXPECT_NEAR(e.total[i], total[i], 4 * se_total) << "parameter " << i;
  }
}

TEST(SobolIndices, LeaveOutAndCountTheBaseRowsOfFailedDesigns) {
  const std::size_t n = 64, k = 2;
  const DesignTable t = saltelli(n, k, SamplingMethod::kSobol, 0, 1);
  std::vector<double> y = evaluate(t, [](const std::vector<double>& x) { return x[0] + x[0] * x[1]; });
  // Row 3 fails in A, row 10 in A_B^(2) and in B: two rows, three designs.
  y[3] = y[n + 10] = y[3 * n + 10] = std::numeric_limits<double>::quiet_NaN();
  const SobolEstimate e = sobol_indices(y, n, k, {.seed = 1});
  EXPECT_EQ(e.rows_used, n - 2);
  EXPECT_EQ(e.failed_designs, 3u);
  // The same indices as the design without those rows.
  std::vector<double> kept;
  for (std::size_t m = 0; m < k + 2; ++m)
    for (std::size_t j = 0; j < n; ++j)
      if (j != 3 && j != 10) kept.push_back(y[m * n + j]);
  const SobolEstimate ref = sobol_indices(kept, n - 2, k, {.seed = 1});
  for (std::size_t i = 0; i < k; ++i) {
    EXPECT_DOUBLE_EQ(e.first[i], ref.first[i]);
    EXPECT_DOUBLE_EQ(e.total[i], ref.total[i]);
    EXPECT_TRUE(std::isfinite(e.first_ci[2 * i]));
  }
  // Fewer than two usable rows: no indices, no intervals.
  std::vector<double> none(y.size(), std::numeric_limits<double>::quiet_NaN());
  none[0] = 1;
  const SobolEstimate empty = sobol_indices(none, n, k);
  EXPECT_EQ(empty.rows_used, 0u);
  EXPECT_EQ(empty.failed_designs, none.size() - 1);
  EXPECT_TRUE(std::isnan(empty.first[0]) && std::isnan(empty.total_ci[1]));
}

std::string rejection(const Json& j) {
  try {
    parse_spec(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SaltelliSpec, CountsNTimesKPlusTwoDesignsAndRefusesWhatItCannotApportion) {
  Json j = Json::parse(R"({"axes": {"airspeed": [0, 10, 20], "pitch": [-90, -45, 0]},
      "sensitivities": ["m"],
      "sampling": {"method": "saltelli", "base": "latin_hypercube", "samples": 6,
                   "ranges": {"m": [0.8, 0.95], "CDa": [0.1, 0.2], "T_cap": [5, 7]}}})");
  const Spec s = parse_spec(j);
  EXPECT_EQ(s.design_count(), 6u * 5u);
  EXPECT_EQ(s.designs.saltelli_rows, 6u);
  j["axes"]["pitch"] = {-90, -40, 0};
  EXPECT_NE(rejection(j).find("spec: axes.pitch: sampling.method \"saltelli\" apportions the corridor widths at -45 "
                              "and -90 degree: the pitch axis must hold both rows (it lacks -45)"),
            std::string::npos)
      << rejection(j);
  j["axes"]["pitch"] = {-90, -45};
  j.erase("sensitivities");
  EXPECT_NE(rejection(j).find("spec: sensitivities: sampling.method \"saltelli\" writes its Sobol indices"),
            std::string::npos)
      << rejection(j);
  j["sensitivities"] = true;
  j["sampling"]["samples"] = 1;
  EXPECT_NE(rejection(j).find("spec: sampling.samples: 1: must be in [2, 10000000]"), std::string::npos)
      << rejection(j);
  j["sampling"]["samples"] = 4;
  j["sampling"]["base"] = "saltelli";
  EXPECT_NE(rejection(j).find("spec: sampling.base: \"saltelli\": accepted: \"latin_hypercube\", \"sobol\""),
            std::string::npos)
      << rejection(j);
  j["sampling"]["base"] = "sobol";
  j["sampling"]["ranges"] = Json::parse(R"({"m": [0.8, 0.9], "CDa": [0.1, 0.2], "CLa": [3, 4], "Cmq": [-2, -1],
                                           "D": [0.1, 0.2], "S": [0.1, 0.2]})");
  EXPECT_NE(rejection(j).find("spec: sampling.ranges: 6 parameters: sobol takes at most 5 as the base of saltelli"),
            std::string::npos)
      << rejection(j);
}

}  // namespace
}  // namespace tailsweep::jobs
