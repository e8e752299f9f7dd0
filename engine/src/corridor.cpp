// Exact ends of the trimmable airspeed intervals of a pitch row (corridor.hpp).
#include "tailsweep/engine/corridor.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "tailsweep/model/autodiff.hpp"
#include "tailsweep/model/propulsion.hpp"

#include "damped_newton.hpp"
#include "trim_curve.hpp"
#include "trim_residual.hpp"

namespace tailsweep::engine {
namespace {

using internal::NewtonResult;
using internal::TrimBox;

constexpr double kBisection = 1e-9;  // m/s: width the bisection on the branch stops at
constexpr double kProbe = 0.5 * kCorridorTolerance;  // m/s beyond an end: does another root go on?
constexpr int kRestarts = 8;         // branches followed past one another's ends
constexpr double kActive = 1e-6;     // share of a variable's range: at its bound

/// The trim variables of a trimmed point (throttle from its thrust).
TrimVariables variables_of(const model::Vehicle& v, double V, const TrimPoint& p) {
  const double limit = model::thrust_limit(v, V * std::cos(p.alpha_out));
  return {p.alpha_out, p.elevon, limit > 0 ? p.thrust / limit : 0.0};
}

bool polished(const NewtonResult& r, const TrimOptions& o) { return r.finite && r.J < o.polish_tolerance; }

/// Solves R(V, x) = 0 for V and the two variables not pinned: variable
/// `fixed` of x stays at its bound. Newton with the exact Jacobian (AD in
/// V too). Returns false unless it converges inside the box near `V`.
bool solve_with_active_bound(const model::Vehicle& v, double pitch, const TrimBox& box, int fixed, double& V,
                             TrimVariables& x) {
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
      if (!inside || std::abs(speed - V) > kCorridorTolerance) return false;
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
/// `x` (a trim at `inside`) can be followed by local polishing: bisection,
/// then, if a bound limits it there, the exact solve with that bound active.
double branch_end(const model::Vehicle& v, const TrimOptions& o, const TrimBox& box, double pitch, double inside,
                  double outside, TrimVariables x) {
  double lo = inside, hi = outside;
  while (std::abs(hi - lo) > kBisection) {
    const double mid = 0.5 * (lo + hi);
    const NewtonResult r = internal::damped_newton(v, mid, pitch, box, x, o.polish_tolerance, o.newton_max_iterations);
    if (polished(r, o)) {
      lo = mid;
      x = r.x;
    } else {
      hi = mid;
    }
  }
  const std::array<double, 3> y{x.alpha_out, x.elevon, x.throttle};
  const std::array<double, 3> l{box.lower.alpha_out, box.lower.elevon, box.lower.throttle};
  const std::array<double, 3> u{box.upper.alpha_out, box.upper.elevon, box.upper.throttle};
  int fixed = -1;
  double nearest = kActive;
  for (int k = 0; k < 3; ++k) {
    const double d = std::min(y[k] - l[k], u[k] - y[k]) / (u[k] - l[k]);
    if (d < nearest) {
      nearest = d;
      fixed = k;
    }
  }
  double V = lo;
  if (fixed >= 0 && lo != 0.0) solve_with_active_bound(v, pitch, box, fixed, V, x);
  return V;
}

}  // namespace

double interval_end(const model::Vehicle& v, const TrimOptions& options, double pitch_rad, double inside,
                    double outside) {
  TrimOptions o = options;
  o.method = TrimMethod::kFast;
  const TrimBox box = internal::trim_box(o);
  const double direction = outside > inside ? 1.0 : -1.0;
  for (int restart = 0; restart < kRestarts; ++restart) {
    const TrimPoint p = trim_point(v, inside, pitch_rad, o);
    if (p.status != TrimStatus::kTrimmed) return inside;
    const double end = branch_end(v, o, box, pitch_rad, inside, outside, variables_of(v, inside, p));
    const double probe = end + direction * kProbe;
    if ((outside - probe) * direction <= 0 || trim_point(v, probe, pitch_rad, o).status != TrimStatus::kTrimmed)
      return end;
    inside = probe;  // another root trims beyond this branch's end: follow it
  }
  return inside;
}

std::vector<AirspeedInterval> row_intervals(const model::Vehicle& v, const TrimOptions& options, double pitch_rad,
                                            std::span<const double> airspeed_mps,
                                            std::span<const std::uint8_t> trimmed) {
  std::vector<AirspeedInterval> out;
  const std::size_t n = airspeed_mps.size();
  for (std::size_t a = 0; a < n;) {
    if (!trimmed[a]) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < n && trimmed[b + 1]) ++b;
    AirspeedInterval i{airspeed_mps[a], airspeed_mps[b]};
    if (a > 0) i.lo = interval_end(v, options, pitch_rad, airspeed_mps[a], airspeed_mps[a - 1]);
    if (b + 1 < n) i.hi = interval_end(v, options, pitch_rad, airspeed_mps[b], airspeed_mps[b + 1]);
    out.push_back(i);
    a = b + 1;
  }
  return out;
}

std::vector<std::uint8_t> reachable_pitches(const model::Vehicle& v, const TrimOptions& options,
                                            double airspeed_mps, std::span<const double> pitch_rad) {
  const internal::TrimCurve curve = internal::trace_trim_curve(v, airspeed_mps, options);
  const auto reach = internal::feasible_pitch(curve, options.elevon_limit_rad);
  std::vector<std::uint8_t> out(pitch_rad.size(), 0);
  for (std::size_t p = 0; p < pitch_rad.size(); ++p)
    out[p] = std::any_of(reach.begin(), reach.end(),
                         [&](const auto& r) { return pitch_rad[p] >= r.first && pitch_rad[p] <= r.second; });
  return out;
}

}  // namespace tailsweep::engine
