// Jansen's estimators on a Saltelli design, bootstrapped (sobol_indices.hpp).
#include "tailsweep/jobs/sobol_indices.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tailsweep/model/splitmix.hpp"

namespace tailsweep::jobs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Jansen's first-order and total indices over the base rows `rows` (with
/// repeats), written to first[i], total[i].
void jansen(std::span<const double> y, std::size_t n, std::size_t k, std::span<const std::size_t> rows,
            std::span<double> first, std::span<double> total) {
  const auto m = static_cast<double>(rows.size());
  double sum = 0, squares = 0;
  for (std::size_t j : rows) sum += y[j] + y[n + j];
  const double mean = sum / (2 * m);
  for (std::size_t j : rows)  // two passes: exactly 0 for a constant output
    for (double v : {y[j], y[n + j]}) squares += (v - mean) * (v - mean);
  const double variance = squares / (2 * m - 1);
  for (std::size_t i = 0; i < k; ++i) {
    double db = 0, da = 0;
    for (std::size_t j : rows) {
      const double ab = y[(2 + i) * n + j];
      db += (y[n + j] - ab) * (y[n + j] - ab);
      da += (y[j] - ab) * (y[j] - ab);
    }
    const bool defined = rows.size() >= 2 && variance > 0;
    first[i] = defined ? (variance - db / (2 * m)) / variance : kNaN;
    total[i] = defined ? da / (2 * m) / variance : kNaN;
  }
}

/// The `q` quantile (linear interpolation) of the finite values of `v`.
double quantile(std::vector<double> v, double q) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

SobolEstimate sobol_indices(std::span<const double> y, std::size_t n, std::size_t k, const SobolBootstrap& b) {
  if (y.size() != n * (k + 2))
    throw std::invalid_argument("sobol_indices: " + std::to_string(y.size()) + " values, a Saltelli design of " +
                                std::to_string(n) + " rows over " + std::to_string(k) + " parameters has " +
                                std::to_string(n * (k + 2)));
  if (!(b.level > 0 && b.level < 1)) throw std::invalid_argument("sobol_indices: level must be in (0, 1)");
  SobolEstimate e;
  std::vector<std::size_t> rows;
  for (std::size_t j = 0; j < n; ++j) {
    bool complete = true;
    for (std::size_t m = 0; m < k + 2; ++m)
      if (std::isnan(y[m * n + j])) {
        complete = false;
        ++e.failed_designs;
      }
    if (complete) rows.push_back(j);
  }
  e.rows_used = rows.size();
  e.first.assign(k, kNaN);
  e.total.assign(k, kNaN);
  e.first_ci.assign(2 * k, kNaN);
  e.total_ci.assign(2 * k, kNaN);
  if (rows.size() < 2) return e;
  jansen(y, n, k, rows, e.first, e.total);
  // Bootstrap: [parameter][resample] of each index.
  std::vector<std::vector<double>> first(k, std::vector<double>(b.resamples)), total = first;
  std::vector<std::size_t> resampled(rows.size());
  std::vector<double> f(k), t(k);
  model::SplitMix64 rng{b.seed};
  for (std::size_t r = 0; r < b.resamples; ++r) {
    for (std::size_t& j : resampled) j = rows[rng.next() % rows.size()];
    jansen(y, n, k, resampled, f, t);
    for (std::size_t i = 0; i < k; ++i) {
      first[i][r] = f[i];
      total[i][r] = t[i];
    }
  }
  const double tail = (1 - b.level) / 2;
  for (std::size_t i = 0; i < k; ++i) {
    e.first_ci[2 * i] = quantile(first[i], tail);
    e.first_ci[2 * i + 1] = quantile(first[i], 1 - tail);
    e.total_ci[2 * i] = quantile(total[i], tail);
    e.total_ci[2 * i + 1] = quantile(total[i], 1 - tail);
  }
  return e;
}

}  // namespace tailsweep::jobs
