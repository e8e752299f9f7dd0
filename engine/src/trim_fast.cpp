// The `fast` trim method. At one airspeed the trims of all pitches lie on
// one curve: for a given alpha_out and throttle the moment fixes the elevon
// (the loads are affine in it), and the remaining aero + thrust force must
// equal the weight in magnitude; its direction then *is* the pitch. So the
// curve is traced once per airspeed over an alpha_out grid (roots in the
// throttle bracketed on a grid and refined), every pitch of the column is
// seeded from the curve where it crosses that pitch, and each seed is
// polished by damped Newton with the exact Jacobian. Pitches the curve does
// not reach get a cheap infeasibility search: damped Newton from the
// nearest curve point, then from deterministic random starts, classified by
// the paper's thresholds. Nothing here is random in the run-to-run sense.
#include "trim_fast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tailsweep/model/autodiff.hpp"

#include "damped_newton.hpp"
#include "tailsweep/model/units.hpp"
#include "trim_residual.hpp"
#include "trim_search.hpp"

namespace tailsweep::engine::internal {
namespace {

/// A point of the trim curve at this airspeed.
struct CurvePoint {
  double alpha;     ///< alpha_out, rad
  double throttle;  ///< s in [0, 1]
  double elevon;    ///< rad, from the moment balance (may lie outside its bound)
  double pitch;     ///< rad, direction of the aero + thrust force
};

/// Force balance at (alpha, throttle) with the elevon that zeroes the moment.
struct Balance {
  bool ok = false;
  double excess = 0;  ///< |F| - m g, N (root: a trim at some pitch)
  double elevon = 0;
  double pitch = 0;
};

Balance balance(const model::Vehicle& v, double airspeed, double alpha, double throttle) {
  using Ad = model::Dual<1>;
  const Ad de(0.0, 1, 0);
  const std::array<Ad, 3> r =
      trim_residual_t(v, airspeed, 0.0, Ad(alpha), de, Ad(throttle));  // pitch 0: R1 = Z_a - T + W
  Balance b;
  const double dm = r[2].derivatives()[0];
  const double m0 = r[2].value();
  if (std::abs(dm) < 1e-14) {
    if (std::abs(m0) > 1e-12) return b;
    b.elevon = 0.0;
  } else {
    b.elevon = -m0 / dm;
  }
  const double weight = v.m * model::kGravity;
  const double fx = r[0].value() + r[0].derivatives()[0] * b.elevon;
  const double fz = weight - (r[1].value() + r[1].derivatives()[0] * b.elevon);
  b.excess = std::hypot(fx, fz) - weight;
  b.pitch = std::atan2(fx, fz);
  b.ok = std::isfinite(b.excess);
  return b;
}

/// Roots of the force balance in the throttle at one alpha_out, bracketed on
/// a uniform grid and refined by the Illinois variant of regula falsi.
void throttle_roots(const model::Vehicle& v, double airspeed, double alpha, int samples,
                    std::vector<CurvePoint>& out) {
  Balance prev = balance(v, airspeed, alpha, 0.0);
  double s_prev = 0.0;
  for (int k = 1; k < samples; ++k) {
    const double s = static_cast<double>(k) / (samples - 1);
    const Balance cur = balance(v, airspeed, alpha, s);
    if (prev.ok && cur.ok && (prev.excess == 0.0 || (prev.excess < 0) != (cur.excess < 0))) {
      double a = s_prev, b = s, fa = prev.excess, fb = cur.excess;
      Balance root = std::abs(fa) < std::abs(fb) ? prev : cur;
      double s_root = std::abs(fa) < std::abs(fb) ? a : b;
      int side = 0;
      for (int it = 0; it < 30 && std::abs(root.excess) > 1e-9 && fa != fb; ++it) {
        const double c = b - fb * (b - a) / (fb - fa);
        const Balance m = balance(v, airspeed, alpha, c);
        if (!m.ok) break;
        root = m;
        s_root = c;
        if ((m.excess < 0) == (fb < 0)) {
          b = c;
          fb = m.excess;
          if (side == -1) fa *= 0.5;
          side = -1;
        } else {
          a = c;
          fa = m.excess;
          if (side == 1) fb *= 0.5;
          side = 1;
        }
      }
      out.push_back({alpha, s_root, root.elevon, root.pitch});
    }
    prev = cur;
    s_prev = s;
  }
}

/// Pieces of the curve between neighbouring alpha_out samples.
struct Segment {
  CurvePoint a, b;
};

std::vector<Segment> trace_curve(const model::Vehicle& v, double airspeed, const TrimOptions& o) {
  const int n = o.curve_alpha_samples;
  std::vector<std::vector<CurvePoint>> roots(n);
  for (int i = 0; i < n; ++i) {
    const double alpha = -o.alpha_limit_rad + 2.0 * o.alpha_limit_rad * i / (n - 1);
    throttle_roots(v, airspeed, alpha, o.curve_thrust_samples, roots[i]);
  }
  std::vector<Segment> segments;
  constexpr double kMaxPitchJump = 0.5;  // rad; larger: not the same branch
  for (int i = 0; i + 1 < n; ++i) {
    for (const CurvePoint& p : roots[i]) {
      const CurvePoint* best = nullptr;
      for (const CurvePoint& q : roots[i + 1])
        if (!best || std::abs(q.throttle - p.throttle) < std::abs(best->throttle - p.throttle)) best = &q;
      if (best && std::abs(best->pitch - p.pitch) < kMaxPitchJump) segments.push_back({p, *best});
    }
  }
  return segments;
}

/// Seeds where the curve crosses `pitch`, ordered by |alpha_out|.
std::vector<TrimVariables> seeds_at(const std::vector<Segment>& segments, double pitch,
                                    double elevon_limit) {
  constexpr double kElevonMargin = 0.05;  // rad: seeds just outside still polish onto the bound
  std::vector<TrimVariables> seeds;
  for (const Segment& s : segments) {
    const double lo = std::min(s.a.pitch, s.b.pitch);
    const double hi = std::max(s.a.pitch, s.b.pitch);
    if (pitch < lo || pitch > hi) continue;
    const double t = hi > lo ? (pitch - s.a.pitch) / (s.b.pitch - s.a.pitch) : 0.0;
    TrimVariables x{s.a.alpha + t * (s.b.alpha - s.a.alpha),
                    s.a.elevon + t * (s.b.elevon - s.a.elevon),
                    s.a.throttle + t * (s.b.throttle - s.a.throttle)};
    if (std::abs(x.elevon) <= elevon_limit + kElevonMargin) seeds.push_back(x);
  }
  std::sort(seeds.begin(), seeds.end(), preferred_root);
  return seeds;
}

/// The curve point whose pitch is nearest `pitch` (start of the infeasibility search).
TrimVariables nearest_on_curve(const std::vector<Segment>& segments, double pitch) {
  TrimVariables x{0.0, 0.0, 0.5};
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) {
    const double d = std::abs(s.a.pitch - pitch);
    if (d < best) {
      best = d;
      x = {s.a.alpha, s.a.elevon, s.a.throttle};
    }
  }
  return x;
}

}  // namespace

std::vector<TrimPoint> trim_column_fast(const model::Vehicle& v, double airspeed,
                                        std::span<const double> pitch, const TrimOptions& o,
                                        std::uint64_t point_index0) {
  const TrimBox box = trim_box(o);
  const std::vector<Segment> segments = trace_curve(v, airspeed, o);
  std::vector<TrimPoint> out;
  out.reserve(pitch.size());
  for (std::size_t j = 0; j < pitch.size(); ++j) {
    const double th = pitch[j];
    std::int32_t iterations = 0;
    // Polish the seeds in order of |alpha_out|; a later seed can only give a
    // preferred root if it starts at a smaller |alpha_out| than the root.
    NewtonResult root;
    bool found = false;
    for (const TrimVariables& seed : seeds_at(segments, th, o.elevon_limit_rad)) {
      if (found && !preferred_root(seed, root.x)) break;
      const NewtonResult r = damped_newton(v, airspeed, th, box, seed, o.polish_tolerance,
                                           o.newton_max_iterations);
      iterations += r.iterations;
      if (r.finite && r.J < o.polish_tolerance && (!found || preferred_root(r.x, root.x))) {
        root = r;
        found = true;
      }
    }
    if (found) {
      out.push_back(make_point(v, airspeed, th, root, TrimStatus::kTrimmed, iterations));
      continue;
    }
    const TrimVariables near = nearest_on_curve(segments, th);
    const auto attempt = [&](int k) {
      TrimVariables start = k == 0 ? near : (k == 1 ? TrimVariables{0.0, 0.0, 0.5}
                                                    : random_start(box, o.seed, point_index0 + j, k));
      return damped_newton(v, airspeed, th, box, start, o.polish_tolerance, o.newton_max_iterations);
    };
    NewtonResult best;
    const TrimStatus status = classify(o, attempt, best, iterations);
    out.push_back(make_point(v, airspeed, th, best, status, iterations));
  }
  return out;
}

}  // namespace tailsweep::engine::internal
