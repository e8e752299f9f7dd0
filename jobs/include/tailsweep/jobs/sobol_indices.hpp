// Sobol indices from Saltelli's sample design (designs.hpp, SaltelliDesigns)
// by Jansen's estimators, with bootstrap confidence intervals.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace tailsweep::jobs {

/// First-order and total Sobol indices of one output (dimensionless).
struct SobolEstimate {
  std::vector<double> first, total;        ///< per parameter; NaN without two usable rows or with zero variance
  std::vector<double> first_ci, total_ci;  ///< [parameter][lower, upper], percentile bootstrap
  std::size_t rows_used = 0;               ///< base rows whose k + 2 designs all have a value
  std::size_t failed_designs = 0;          ///< designs without a value (NaN)
};

/// Bootstrap settings: `resamples` resamplings of the base rows, intervals
/// at confidence `level`.
struct SobolBootstrap {
  std::size_t resamples = 1000;
  double level = 0.95;
  std::uint64_t seed = 1;
};

/// The indices of output `y` (one value per design of a Saltelli design of
/// `n` base rows over `k` parameters, in DesignTable::saltelli_rows order;
/// NaN where a design has no value). A base row counts only where all its
/// k + 2 designs have a value: the others are left out (and counted), never
/// filled in. With f_A, f_B, f_ABi the row's values, over the m rows used,
/// V the variance of the 2m values f_A, f_B,
///   S_i  = (V - sum (f_B - f_ABi)^2 / (2m)) / V     (Jansen, first order)
///   S_Ti = sum (f_A - f_ABi)^2 / (2m) / V           (Jansen, total)
/// Intervals: percentiles of the indices over `b.resamples` resamplings of
/// the m rows with replacement (a SplitMix64 stream from b.seed).
SobolEstimate sobol_indices(std::span<const double> y, std::size_t n, std::size_t k, const SobolBootstrap& b = {});

}  // namespace tailsweep::jobs
