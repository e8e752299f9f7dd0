// Exact ends of the trimmable airspeed intervals of a pitch row (corridor.hpp).
#include "tailsweep/engine/corridor.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "tailsweep/model/autodiff.hpp"

#include "damped_newton.hpp"
#include "trim_curve.hpp"
#include "trim_deadline.hpp"
#include "trim_fast.hpp"
#include "trim_residual.hpp"

namespace tailsweep::engine {
namespace {

using internal::NewtonResult;
using internal::TrimBox;

constexpr double kBisection = 1e-9;  // m/s: width the bisection on the branch stops at
constexpr double kCoarse = 1e-4;     // m/s: bracket the exact solve with an active bound starts from
// m/s beyond an end: does another root go on? Well clear of the blur of
// the polish tolerance (|R| < 1e-6 N holds up to about 1e-6 m/s past an end).
constexpr double kProbe = 1e-4;
constexpr int kProbeAlphaSamples = 17;
constexpr int kProbeThrustSamples = 5;
constexpr double kProbeTolerance = 0.05;  // rad
// rad: the probe's trace locates folds this coarsely; its seeds are polished
// by Newton all the same, which decides.
constexpr double kProbeMinCell = 1e-2;
constexpr int kRestarts = 8;         // branches followed past one another's ends
constexpr int kBranchIterations = 15;  // damped-Newton iterations per step along a branch
constexpr double kOnBound = 1e-9;      // share of a variable's range within which it sits on a bound

bool polished(const NewtonResult& r, const TrimOptions& o) { return r.finite && r.J < o.polish_tolerance; }

/// Solves R(V, x) = 0 for V and the two variables not pinned: variable
/// `fixed` of x stays at its nearer bound. Newton with the exact Jacobian
/// (AD in V too), from V and x. Returns false unless it converges inside
/// the box with V in [lo, hi].
bool solve_with_active_bound(const model::Vehicle& v, double pitch, const TrimBox& box, int fixed, double lo_V,
                             double hi_V, double& V, TrimVariables& x) {
  using Ad = model::Dual<3>;
  std::array<double, 3> y{x.alpha_out, x.elevon, x.throttle};
  std::array<double, 3> lo{box.lower.alpha_out, box.lower.elevon, box.lower.throttle};
  std::array<double, 3> hi{box.upper.alpha_out, box.upper.elevon, box.upper.throttle};
  y[fixed] = std::abs(y[fixed] - lo[fixed]) < std::abs(y[fixed] - hi[fixed]) ? lo[fixed] : hi[fixed];
  double speed = V;
  for (int it = 0; it < 30; ++it) {
    // Unknowns: V (slot `fixed`) and the two free variables.
    std::array<Ad, 3> var;
    for (int k = 0; k < 3; ++k) var[k] = k == fixed ? Ad(y[k]) : Ad(y[k], 3, k);
    const Ad Vd(speed, 3, fixed);
    const std::array<Ad, 3> r = internal::trim_residual_t(v, Vd, pitch, var[0], var[1], var[2]);
    Eigen::Matrix3d jac;
    Eigen::Vector3d res;
    for (int i = 0; i < 3; ++i) {
      res[i] = r[i].value();
      for (int k = 0; k < 3; ++k) jac(i, k) = r[i].derivatives()[k];
    }
    if (!res.allFinite() || !jac.allFinite()) return false;
    if (res.squaredNorm() < 1e-26) {
      const bool inside = [&] {
        for (int k = 0; k < 3; ++k)
          if (y[k] < lo[k] - 1e-12 || y[k] > hi[k] + 1e-12) return false;
        return true;
      }();
      if (!inside || speed < lo_V - kBisection || speed > hi_V + kBisection) return false;
      V = speed;
      x = {y[0], y[1], y[2]};
      return true;
    }
    const Eigen::Vector3d step = jac.partialPivLu().solve(-res);
    if (!step.allFinite()) return false;
    for (int k = 0; k < 3; ++k) (k == fixed ? speed : y[k]) += step[k];
  }
  return false;
}

/// The last airspeed from `inside` towards `outside` at which the root
/// `x` (a trim at `inside`) can be followed by local polishing: bisection
/// to kCoarse, then the exact solve with the bound nearest the root active;
/// if that fails (a fold of the curve, no bound), bisection to kBisection.
EndPoint branch_end(const model::Vehicle& v, const TrimOptions& o, const TrimBox& box, double pitch, double inside,
                    double outside, TrimVariables x) {
  double lo = inside, hi = outside;
  bool exact_tried = false;
  while (std::abs(hi - lo) > kBisection) {
    if (!exact_tried && std::abs(hi - lo) < kCoarse && lo != 0.0) {
      exact_tried = true;
      const std::array<double, 3> y{x.alpha_out, x.elevon, x.throttle};
      const std::array<double, 3> l{box.lower.alpha_out, box.lower.elevon, box.lower.throttle};
      const std::array<double, 3> u{box.upper.alpha_out, box.upper.elevon, box.upper.throttle};
      int fixed = 0;
      double nearest = 2.0;
      for (int k = 0; k < 3; ++k)
        if (const double d = std::min(y[k] - l[k], u[k] - y[k]) / (u[k] - l[k]); d < nearest) {
          nearest = d;
          fixed = k;
        }
      double V = lo;
      TrimVariables z = x;
      if (solve_with_active_bound(v, pitch, box, fixed, std::min(lo, hi), std::max(lo, hi), V, z))
        return {V, z, EndKind::kBound, fixed};
    }
    const double mid = 0.5 * (lo + hi);
    const NewtonResult r = internal::damped_newton(v, mid, pitch, box, x, o.polish_tolerance, kBranchIterations);
    if (polished(r, o)) {
      lo = mid;
      x = r.x;
    } else {
      hi = mid;
    }
  }
  // Polishing clips to the box: a variable left on its bound limits the
  // branch there (the exact solve above did not converge); else a fold.
  const std::array<double, 3> y{x.alpha_out, x.elevon, x.throttle};
  const std::array<double, 3> l{box.lower.alpha_out, box.lower.elevon, box.lower.throttle};
  const std::array<double, 3> u{box.upper.alpha_out, box.upper.elevon, box.upper.throttle};
  for (int k = 0; k < 3; ++k)
    if (std::min(y[k] - l[k], u[k] - y[k]) <= kOnBound * (u[k] - l[k])) return {lo, x, EndKind::kBound, k};
  return {lo, x, EndKind::kFold, -1};
}

}  // namespace

/// The kept curves, replaced oldest first.
struct ProbeCurves::Curves {
  static constexpr std::size_t kKept = 4;  // a row's ends lie at a few airspeeds
  std::array<internal::TrimCurve, kKept> curve;
  std::size_t size = 0, next = 0;
};

ProbeCurves::ProbeCurves() : curves_(std::make_unique<Curves>()) {}
ProbeCurves::~ProbeCurves() = default;

TrimPoint ProbeCurves::decide(const model::Vehicle& v, double airspeed_mps, double pitch_rad,
                              const TrimOptions& probe_options) {
  Curves& c = *curves_;
  const internal::TrimCurve* near = nullptr;
  for (std::size_t k = 0; k < c.size; ++k) {
    const internal::TrimCurve& kept = c.curve[k];
    const double gap = std::abs(kept.airspeed - airspeed_mps);
    // A curve at rest (alpha_out undefined) seeds only a probe at rest.
    if ((kept.airspeed == 0.0) == (airspeed_mps == 0.0) && gap <= kProbeReuse &&
        (!near || gap < std::abs(near->airspeed - airspeed_mps)))
      near = &kept;
  }
  if (!near) {
    c.curve[c.next] = internal::trace_trim_curve(v, airspeed_mps, probe_options);
    near = &c.curve[c.next];
    c.next = (c.next + 1) % Curves::kKept;
    c.size = std::min(c.size + 1, Curves::kKept);
  }
  return internal::trim_column_on_curve(v, airspeed_mps, *near, std::span<const double>(&pitch_rad, 1), probe_options,
                                        internal::Deadline::max())
      .front();
}

EndPoint interval_end_point(const model::Vehicle& v, const TrimOptions& options, double pitch_rad, double inside,
                            const TrimVariables& root, double outside, ProbeCurves* probes) {
  TrimOptions o = options;
  o.method = TrimMethod::kFast;
  // The probe asks only whether a trim exists (damped Newton decides it):
  // a coarser start of the curve's trace, refined where it must be all the same.
  TrimOptions probe_options = o;
  probe_options.curve_alpha_samples = std::min(o.curve_alpha_samples, kProbeAlphaSamples);
  probe_options.curve_thrust_samples = std::min(o.curve_thrust_samples, kProbeThrustSamples);
  probe_options.curve_tolerance = std::max(o.curve_tolerance, kProbeTolerance);
  probe_options.curve_min_cell = std::max(o.curve_min_cell, kProbeMinCell);
  const TrimBox box = internal::trim_box(o);
  const double direction = outside > inside ? 1.0 : -1.0;
  TrimVariables x = root;
  for (int restart = 0; restart < kRestarts; ++restart) {
    const EndPoint end = branch_end(v, o, box, pitch_rad, inside, outside, x);
    const double probe = end.airspeed + direction * kProbe;
    if ((outside - probe) * direction <= 0) return end;
    const TrimPoint p = probes ? probes->decide(v, probe, pitch_rad, probe_options)
                               : trim_point(v, probe, pitch_rad, probe_options);
    if (p.status != TrimStatus::kTrimmed) return end;
    inside = probe;  // another root trims beyond this branch's end: follow it
    x = trim_variables(v, probe, p);
  }
  return {inside, x, EndKind::kUnresolved, -1};
}

double interval_end(const model::Vehicle& v, const TrimOptions& options, double pitch_rad, double inside,
                    const TrimVariables& root, double outside) {
  return interval_end_point(v, options, pitch_rad, inside, root, outside).airspeed;
}

std::vector<AirspeedInterval> row_intervals(const model::Vehicle& v, const TrimOptions& options, double pitch_rad,
                                            std::span<const double> airspeed_mps,
                                            std::span<const std::uint8_t> trimmed,
                                            std::span<const TrimVariables> roots,
                                            std::vector<IntervalEndPoints>* ends, ProbeCurves* probes) {
  std::vector<AirspeedInterval> out;
  if (ends) ends->clear();
  const std::size_t n = airspeed_mps.size();
  for (std::size_t a = 0; a < n;) {
    if (!trimmed[a]) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < n && trimmed[b + 1]) ++b;
    AirspeedInterval i{airspeed_mps[a], airspeed_mps[b]};
    IntervalEndPoints e;
    if (a > 0) {
      e.lo = interval_end_point(v, options, pitch_rad, airspeed_mps[a], roots[a], airspeed_mps[a - 1], probes);
      i.lo = e.lo->airspeed;
    }
    if (b + 1 < n) {
      e.hi = interval_end_point(v, options, pitch_rad, airspeed_mps[b], roots[b], airspeed_mps[b + 1], probes);
      i.hi = e.hi->airspeed;
    }
    // A grid point classified no trim that does trim (its neighbours' ends
    // both reach it): one interval, not two meeting there.
    if (!out.empty() && i.lo - out.back().hi <= kCorridorTolerance) {
      out.back().hi = i.hi;
      if (ends) ends->back().hi = e.hi;
    } else {
      out.push_back(i);
      if (ends) ends->push_back(e);
    }
    a = b + 1;
  }
  return out;
}

}  // namespace tailsweep::engine
