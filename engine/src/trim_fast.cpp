// The `fast` trim method. At one airspeed the trims of all pitches lie on
// one curve (trim_curve.hpp), traced once per airspeed. Every crossing of
// a pitch with the curve seeds a damped-Newton polish with the exact
// Jacobian; each that converges is a root, distinct roots are counted and
// the one with the smallest |alpha_out| is stored. A pitch that the
// feasible part of the curve does not reach is a certified no trim; its
// residual is the smallest J of a local minimisation from the nearest
// feasible curve point and the nearest curve point. Nothing here is random.
#include "trim_fast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "damped_newton.hpp"
#include "trim_curve.hpp"
#include "trim_search.hpp"

namespace tailsweep::engine::internal {
namespace {

/// Two polished roots closer than this in every variable are one trim.
constexpr double kSameRoot = 1e-6;  // rad, rad, -
/// Without no_trim_residual, J is still minimised at no-trim pitches this
/// close to the pitches the feasible curve reaches: a trim the linear
/// pieces of the trace miss lies there (about 5 curve tolerances).
constexpr double kNearCurve = 0.05;  // rad

/// Distance (rad) from `pitch` to the sorted disjoint intervals `parts`.
double distance_to(const std::vector<std::pair<double, double>>& parts, double pitch) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& [lo, hi] : parts) d = std::min(d, pitch < lo ? lo - pitch : pitch > hi ? pitch - hi : 0.0);
  return d;
}

bool same_root(const TrimVariables& a, const TrimVariables& b, bool at_rest) {
  // At rest alpha_out is undefined: roots differ only in elevon and throttle.
  return (at_rest || std::abs(a.alpha_out - b.alpha_out) < kSameRoot) &&
         std::abs(a.elevon - b.elevon) < kSameRoot && std::abs(a.throttle - b.throttle) < kSameRoot;
}

}  // namespace

std::vector<TrimPoint> trim_column_fast(const model::Vehicle& v, double airspeed,
                                        std::span<const double> pitch, const TrimOptions& o, Deadline deadline) {
  return trim_column_on_curve(v, airspeed, trace_trim_curve(v, airspeed, o), pitch, o, deadline);
}

std::vector<TrimPoint> trim_column_on_curve(const model::Vehicle& v, double airspeed, const TrimCurve& curve,
                                            std::span<const double> pitch, const TrimOptions& o, Deadline deadline) {
  const TrimBox box = trim_box(o);
  const bool at_rest = airspeed == 0.0;
  std::vector<std::pair<double, double>> reached;  // feasible pitches, for !no_trim_residual
  if (!o.no_trim_residual) reached = feasible_pitch(curve, o.elevon_limit_rad);
  std::vector<TrimPoint> out;
  out.reserve(pitch.size());
  std::vector<TrimVariables> seeds;
  std::vector<TrimVariables> roots;
  for (const double th : pitch) {
    if (passed(deadline)) {
      out.push_back(time_limit_point());
      continue;
    }
    std::int32_t iterations = 0;
    NewtonResult best;
    best.J = std::numeric_limits<double>::infinity();
    roots.clear();
    curve_seeds(curve, th, o.elevon_limit_rad, seeds);
    for (const TrimVariables& seed : seeds) {
      const NewtonResult r = damped_newton(v, airspeed, th, box, seed, o.polish_tolerance, o.newton_max_iterations);
      iterations += r.iterations;
      if (!r.finite || !(r.J < o.polish_tolerance)) continue;
      if (std::none_of(roots.begin(), roots.end(), [&](const TrimVariables& x) { return same_root(x, r.x, at_rest); }))
        roots.push_back(r.x);
      if (roots.size() == 1 || preferred_root(r.x, best.x)) best = r;
    }
    if (roots.empty() && !o.no_trim_residual && distance_to(reached, th) > kNearCurve) {
      TrimPoint p = make_point(v, airspeed, th, best, TrimStatus::kNoTrim, iterations);
      p.residual = std::numeric_limits<double>::quiet_NaN();  // not minimised
      out.push_back(p);
      continue;
    }
    if (roots.empty()) {
      // The feasible curve does not reach this pitch: the smallest J nearby.
      const auto near = nearest_on_curve(curve, th, o.elevon_limit_rad);
      for (std::size_t k = 0; k < near.size(); ++k) {
        if (k > 0 && same_root(near[k], near[0], at_rest)) continue;
        const NewtonResult r = damped_newton(v, airspeed, th, box, near[k], o.polish_tolerance, o.newton_max_iterations);
        iterations += r.iterations;
        if (r.finite && r.J < best.J) best = r;
      }
      if (best.J < o.polish_tolerance) roots.push_back(best.x);
    }
    const TrimStatus status = !roots.empty() ? TrimStatus::kTrimmed
                              : std::isfinite(best.J) ? TrimStatus::kNoTrim
                                                      : TrimStatus::kError;
    TrimPoint p = make_point(v, airspeed, th, best, status, iterations);
    p.roots = static_cast<std::int32_t>(roots.size());
    out.push_back(p);
  }
  return out;
}

}  // namespace tailsweep::engine::internal
