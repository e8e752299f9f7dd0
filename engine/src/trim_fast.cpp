// The `fast` trim method. At one airspeed the trims of all pitches lie on
// one curve: for a given alpha_out and throttle the moment fixes the elevon
// (the loads are affine in it), and the remaining aero + thrust force must
// equal the weight in magnitude; its direction then *is* the pitch. So the
// curve is traced once per airspeed over an alpha_out grid (roots in the
// throttle bracketed on a grid and refined), every pitch of the column is
// seeded from the curve where it crosses that pitch, and each seed is
// polished by damped Newton with the exact Jacobian, as is the neighbouring
// pitch's root (continuation along the column). Pitches the curve does
// not reach get a cheap infeasibility search: damped Newton from the
// nearest curve point, then from deterministic random starts, classified by
// the paper's thresholds. Nothing here is random in the run-to-run sense.
#include "trim_fast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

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

/// Pieces of the curve: straight between two crossings of one grid cell.
struct Segment {
  CurvePoint a, b;
};

/// Where the force-balance excess changes sign between two grid nodes.
struct Node {
  double alpha, throttle;
  Balance b;
};

bool crossing(const Node& p, const Node& q, CurvePoint& c) {
  constexpr double kMaxPitchJump = 0.5;  // rad; larger: atan2 wrapped, not one branch
  if (!p.b.ok || !q.b.ok || (p.b.excess < 0) == (q.b.excess < 0)) return false;
  if (std::abs(p.b.pitch - q.b.pitch) > kMaxPitchJump) return false;
  const double t = p.b.excess / (p.b.excess - q.b.excess);
  c = {p.alpha + t * (q.alpha - p.alpha), p.throttle + t * (q.throttle - p.throttle),
       p.b.elevon + t * (q.b.elevon - p.b.elevon), p.b.pitch + t * (q.b.pitch - p.b.pitch)};
  return true;
}

/// Marching squares on the (alpha_out, throttle) grid: the zero contour of
/// the force-balance excess, as segments carrying elevon and pitch.
std::vector<Segment> trace_curve(const model::Vehicle& v, double airspeed, const TrimOptions& o) {
  const int na = o.curve_alpha_samples;
  const int ns = o.curve_thrust_samples;
  std::vector<Node> grid(static_cast<std::size_t>(na) * ns);
  for (int i = 0; i < na; ++i) {
    const double alpha = -o.alpha_limit_rad + 2.0 * o.alpha_limit_rad * i / (na - 1);
    for (int k = 0; k < ns; ++k) {
      const double s = static_cast<double>(k) / (ns - 1);
      grid[i * ns + k] = {alpha, s, balance(v, airspeed, alpha, s)};
    }
  }
  std::vector<Segment> segments;
  for (int i = 0; i + 1 < na; ++i) {
    for (int k = 0; k + 1 < ns; ++k) {
      const Node& n00 = grid[i * ns + k];
      const Node& n10 = grid[(i + 1) * ns + k];
      const Node& n11 = grid[(i + 1) * ns + k + 1];
      const Node& n01 = grid[i * ns + k + 1];
      CurvePoint c[4];
      int m = 0;
      m += crossing(n00, n10, c[m]);
      m += crossing(n10, n11, c[m]);
      m += crossing(n11, n01, c[m]);
      m += crossing(n01, n00, c[m]);
      for (int e = 0; e + 1 < m; e += 2) segments.push_back({c[e], c[e + 1]});
    }
  }
  return segments;
}

/// Seeds where the curve crosses `pitch`, ordered by |alpha_out|, into `seeds`.
void seeds_at(const std::vector<Segment>& segments, double pitch, double elevon_limit,
              std::vector<TrimVariables>& seeds) {
  constexpr double kElevonMargin = 0.05;  // rad: seeds just outside still polish onto the bound
  seeds.clear();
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
  std::vector<TrimVariables> seeds;
  std::optional<TrimVariables> previous_root;  // of the neighbouring pitch: continuation
  for (std::size_t j = 0; j < pitch.size(); ++j) {
    const double th = pitch[j];
    std::int32_t iterations = 0;
    // Polish the seeds in order of |alpha_out|; a later seed can only give a
    // preferred root if it starts at a smaller |alpha_out| than the root.
    NewtonResult root;
    bool found = false;
    seeds_at(segments, th, o.elevon_limit_rad, seeds);
    for (const TrimVariables& seed : seeds) {
      if (found && !preferred_root(seed, root.x)) break;
      const NewtonResult r = damped_newton(v, airspeed, th, box, seed, o.polish_tolerance,
                                           o.newton_max_iterations);
      iterations += r.iterations;
      if (r.finite && r.J < o.polish_tolerance && (!found || preferred_root(r.x, root.x))) {
        root = r;
        found = true;
      }
    }
    // Continuation from the neighbouring pitch's root catches attached-flow
    // roots that the curve grid is too coarse to seed near the stall.
    if (previous_root && (!found || preferred_root(*previous_root, root.x))) {
      const NewtonResult r = damped_newton(v, airspeed, th, box, *previous_root, o.polish_tolerance,
                                           o.newton_max_iterations);
      iterations += r.iterations;
      if (r.finite && r.J < o.polish_tolerance && (!found || preferred_root(r.x, root.x))) {
        root = r;
        found = true;
      }
    }
    previous_root.reset();
    if (found) {
      previous_root = root.x;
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
