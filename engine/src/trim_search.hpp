// What both trim methods share (private to the engine): the paper's
// classification loop, per-point random starts and the stored values.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "damped_newton.hpp"
#include "tailsweep/engine/trim.hpp"

namespace tailsweep::engine::internal {

/// Classifies a point from successive attempts (docs/model.md 5): each
/// attempt returns a damped-Newton result already polished towards
/// polish_tolerance. Best J < polish_tolerance: trimmed; best J above
/// no_trim_threshold after no_trim_tries attempts: no trim; otherwise search
/// again, up to max_tries, then undecided. The best attempt is returned in
/// `best`; `iterations` accumulates.
template <class Attempt>  // NewtonResult attempt(int k)
TrimStatus classify(const TrimOptions& o, Attempt&& attempt, NewtonResult& best, std::int32_t& iterations) {
  best.J = std::numeric_limits<double>::infinity();
  for (int k = 0; k < o.max_tries; ++k) {
    const NewtonResult r = attempt(k);
    iterations += r.iterations;
    if (!r.finite) {
      if (!std::isfinite(best.J)) best = r;
      continue;
    }
    if (r.J < best.J) best = r;
    if (best.J < o.polish_tolerance) return TrimStatus::kTrimmed;
    if (best.J > o.no_trim_threshold && k + 1 >= o.no_trim_tries) return TrimStatus::kNoTrim;
  }
  return std::isfinite(best.J) ? TrimStatus::kUndecided : TrimStatus::kError;
}

/// A uniformly random start in the box, reproducible from (seed, point, k).
TrimVariables random_start(const TrimBox& box, std::uint64_t seed, std::uint64_t point, int k);

/// Seed of the k-th random draw of a point (splitmix64 of seed, point, k).
std::uint64_t point_seed(std::uint64_t seed, std::uint64_t point, int k);

/// Fills a TrimPoint from the variables of a classified point: angles of
/// attack, thrust, flight-path angle and residual. Non-trimmed points keep
/// their residual and iterations; their physical values are NaN.
TrimPoint make_point(const model::Vehicle& v, double airspeed, double pitch, const NewtonResult& r,
                     TrimStatus status, std::int32_t iterations);

/// Smallest-|alpha_out| rule: true if `a` is to be stored instead of `b`.
inline bool preferred_root(const TrimVariables& a, const TrimVariables& b) {
  return std::abs(a.alpha_out) < std::abs(b.alpha_out);
}

}  // namespace tailsweep::engine::internal
