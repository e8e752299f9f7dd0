// Adaptive trace of the trim curve of one airspeed (trim_curve.hpp).
#include "trim_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tailsweep/model/autodiff.hpp"
#include "tailsweep/model/units.hpp"
#include "trim_residual.hpp"

namespace tailsweep::engine::internal {
namespace {

constexpr int kMaxRoots = 8;           // roots in s at one alpha_out (the model has at most 3)
constexpr int kMaxThrustSamples = 129;  // TrimOptions::validate bounds curve_thrust_samples
constexpr double kElevonMargin = 0.05;  // rad: seeds just beyond the bound still polish onto it
constexpr double kDegenerate = 1e-9;    // rad: pitch match of a V = 0 (point) segment
constexpr double kExtremumWidth = 1e-7;  // throttle: an extremum of E in s is located to this

/// E, pitch and elevon with their partial derivatives in (alpha_out, s).
/// No member initialisers: a node's array of samples is filled only as far
/// as it is used (sample() value-initialises each).
struct Sample {
  bool ok;
  double s;
  double E, E_a, E_s;  ///< |F| - m g, N
  double pitch, pitch_a, pitch_s;
  double elevon, elevon_a, elevon_s;
};

using Ad = model::Dual<2>;  ///< derivatives in (alpha_out, s)

/// What the samples at one alpha_out share: the thrust limit and the flow
/// outside the slipstream.
using AtAlpha = TrimAlpha<Ad>;

AtAlpha at_alpha(const model::Vehicle& v, double airspeed, double alpha) {
  return trim_alpha(v, airspeed, Ad(alpha, 2, 0));
}

Sample sample(const model::Vehicle& v, const AtAlpha& at, double s) {
  const Ad t(s, 2, 1);
  // The residual is affine in the elevon: two evaluations in one flow give it exactly.
  const TrimFlow<Ad> flow = trim_flow(v, at, t);
  const std::array<Ad, 3> r0 = trim_residual_at(v, flow, 0.0, 1.0, Ad(0.0));  // pitch 0: its sine, cosine
  const std::array<Ad, 3> r1 = trim_residual_at(v, flow, 0.0, 1.0, Ad(1.0));
  Sample out{};
  out.s = s;
  const Ad dm = r1[2] - r0[2];
  if (!(std::abs(dm.value()) > 1e-14)) return out;  // no elevon authority (no flow)
  const double weight = v.m * model::kGravity;
  const Ad de = -r0[2] / dm;
  const Ad fx = r0[0] + de * (r1[0] - r0[0]);            // X_a = m g sin(theta)
  const Ad fz = weight - (r0[1] + de * (r1[1] - r0[1]));  // T - Z_a = m g cos(theta)
  const double n2 = fx.value() * fx.value() + fz.value() * fz.value();
  const double n = std::sqrt(n2);
  if (!std::isfinite(n) || n == 0.0) return out;
  const auto& dx = fx.derivatives();
  const auto& dz = fz.derivatives();
  out.E = n - weight;
  out.E_a = (fx.value() * dx[0] + fz.value() * dz[0]) / n;
  out.E_s = (fx.value() * dx[1] + fz.value() * dz[1]) / n;
  out.pitch = std::atan2(fx.value(), fz.value());
  out.pitch_a = (fz.value() * dx[0] - fx.value() * dz[0]) / n2;
  out.pitch_s = (fz.value() * dx[1] - fx.value() * dz[1]) / n2;
  out.elevon = de.value();
  out.elevon_a = de.derivatives()[0];
  out.elevon_s = de.derivatives()[1];
  out.ok = std::isfinite(out.E_a + out.E_s + out.pitch_a + out.pitch_s + out.elevon_a + out.elevon_s);
  return out;
}

/// A root in s at one alpha and the rates of the branch through it (per rad of alpha).
struct Root {
  double s, pitch, elevon;
  double dpitch, delevon, ds;
};

struct Node {
  double alpha = 0;
  int n = 0;
  std::array<Root, kMaxRoots> roots;
  /// Smallest |E| / |dE/dalpha| over the minima of |E| in s that are not
  /// roots (rad): to first order, how far in alpha a new pair of roots
  /// could be; a cell wider than this is halved.
  double margin = std::numeric_limits<double>::infinity();
};

void note_near_miss(Node& node, const Sample& x) {
  if (x.ok && x.E_a != 0.0) node.margin = std::min(node.margin, std::abs(x.E / x.E_a));
}

bool positive(const Sample& x) { return x.E >= 0.0; }

void add_root(Node& node, const Sample& x) {
  if (node.n == kMaxRoots || !x.ok) return;
  const double ds = x.E_s != 0.0 ? -x.E_a / x.E_s : 0.0;
  node.roots[node.n++] = {x.s, x.pitch, x.elevon, x.pitch_a + x.pitch_s * ds, x.elevon_a + x.elevon_s * ds, ds};
}

/// The root of E in [lo, hi] (E of opposite signs at the ends): safeguarded Newton.
Sample root_in(const model::Vehicle& v, const AtAlpha& at, Sample lo, Sample hi) {
  const double tolerance = 1e-12 * v.m * model::kGravity;
  Sample x = lo;
  double s = lo.s - lo.E * (hi.s - lo.s) / (hi.E - lo.E);
  for (int it = 0; it < 60; ++it) {
    x = sample(v, at, s);
    if (!x.ok || std::abs(x.E) <= tolerance) break;
    if (positive(x) == positive(lo)) lo = x;
    else hi = x;
    if (std::abs(hi.s - lo.s) < 1e-15) break;
    const double newton = x.s - x.E / x.E_s;
    const bool inside = x.E_s != 0.0 && newton > std::min(lo.s, hi.s) && newton < std::max(lo.s, hi.s);
    s = inside ? newton : 0.5 * (lo.s + hi.s);
  }
  return x;
}

/// All roots in s of E at `alpha`, in increasing s.
Node roots_at(const model::Vehicle& v, double V, double alpha, int samples) {
  const AtAlpha at = at_alpha(v, V, alpha);
  std::array<Sample, kMaxThrustSamples> x;
  for (int j = 0; j < samples; ++j) x[j] = sample(v, at, static_cast<double>(j) / (samples - 1));
  Node node;
  node.alpha = alpha;
  // |E| smallest at a throttle bound, running away from zero inwards.
  if (x[0].ok && (x[0].E > 0) == (x[0].E_s > 0)) note_near_miss(node, x[0]);
  if (const Sample& e = x[samples - 1]; e.ok && (e.E > 0) == (e.E_s < 0)) note_near_miss(node, e);
  for (int j = 0; j + 1 < samples; ++j) {
    const Sample& p = x[j];
    const Sample& q = x[j + 1];
    if (!p.ok || !q.ok) continue;
    if (positive(p) != positive(q)) {
      add_root(node, root_in(v, at, p, q));
      continue;
    }
    // Same sign at both samples: E may still dip through zero between them
    // if it runs towards zero and back (dE/ds changes sign that way).
    const bool towards = positive(p) ? (p.E_s < 0 && q.E_s > 0) : (p.E_s > 0 && q.E_s < 0);
    if (!towards) continue;
    Sample lo = p, hi = q;
    Sample m = p;
    bool crossed = false;
    for (int it = 0; it < 60 && hi.s - lo.s > kExtremumWidth; ++it) {
      m = sample(v, at, 0.5 * (lo.s + hi.s));
      if (!m.ok) break;
      if (positive(m) != positive(p)) {
        add_root(node, root_in(v, at, p, m));
        add_root(node, root_in(v, at, m, q));
        crossed = true;
        break;
      }
      if ((m.E_s < 0) == (lo.E_s < 0)) lo = m;
      else hi = m;
    }
    if (!crossed) note_near_miss(node, m);
  }
  return node;
}

Node node_at(const model::Vehicle& v, double V, double alpha, const TrimOptions& o) {
  return roots_at(v, V, alpha, o.curve_thrust_samples);
}

int sign(double x) { return (x > 0) - (x < 0); }

/// True if the curve is resolved on [a, b] with midpoint m: the same roots
/// throughout, each linear within the tolerance and monotonic in pitch.
bool resolved(const Node& a, const Node& m, const Node& b, double tolerance) {
  if (a.n != b.n || a.n != m.n) return false;
  if (std::min({a.margin, m.margin, b.margin}) < b.alpha - a.alpha) return false;  // roots may appear
  constexpr double kFlat = 1e-8;  // rad: a pitch extremum that moves pitch less is immaterial
  const double width = b.alpha - a.alpha;
  for (int k = 0; k < a.n; ++k) {
    const Root& ra = a.roots[k];
    const Root& rm = m.roots[k];
    const Root& rb = b.roots[k];
    if (std::abs(rm.pitch - 0.5 * (ra.pitch + rb.pitch)) > tolerance) return false;
    if (std::abs(rm.elevon - 0.5 * (ra.elevon + rb.elevon)) > tolerance) return false;
    if (std::abs(rm.s - 0.5 * (ra.s + rb.s)) > tolerance) return false;
    const bool monotonic = sign(ra.dpitch) == sign(rb.dpitch) && sign(ra.dpitch) == sign(rm.dpitch);
    if (!monotonic && (std::abs(ra.dpitch) + std::abs(rb.dpitch)) * width > kFlat) return false;
  }
  return true;
}

CurvePoint point_of(double alpha, const Root& r) { return {alpha, r.s, r.elevon, r.pitch}; }

void push_segment(std::vector<CurveSegment>& out, const CurvePoint& a, const CurvePoint& b) {
  // A jump of more than pi is the atan2 wrap at +-180 deg, not one branch.
  if (std::abs(a.pitch - b.pitch) <= std::numbers::pi) out.push_back({a, b});
}

/// Where the curve leaves the box through the throttle bound `s` between
/// alpha_a and alpha_b (E of opposite signs there): bisection in alpha.
bool exit_point(const model::Vehicle& v, double V, double s, double alpha_a, double alpha_b, CurvePoint& p) {
  Sample a = sample(v, at_alpha(v, V, alpha_a), s);
  const Sample b = sample(v, at_alpha(v, V, alpha_b), s);
  if (!a.ok || !b.ok || positive(a) == positive(b)) return false;
  Sample m = a;
  for (int it = 0; it < 60 && std::abs(alpha_b - alpha_a) > 1e-14; ++it) {
    const double alpha = 0.5 * (alpha_a + alpha_b);
    m = sample(v, at_alpha(v, V, alpha), s);
    if (!m.ok) return false;
    if (positive(m) == positive(a)) alpha_a = alpha;
    else alpha_b = alpha;
  }
  p = {0.5 * (alpha_a + alpha_b), s, m.elevon, m.pitch};
  return true;
}

/// Segments of an accepted cell. Where the number of roots differs (a cell
/// of TrimOptions::curve_min_cell across a fold or a throttle-bound exit), each root of the
/// side with fewer is joined to the nearest in s of the other side, the
/// rest of that side are joined in pairs (the turn of a fold), and a root
/// left over runs to where the curve crosses the nearer throttle bound.
void emit(const model::Vehicle& v, double V, const Node& a, const Node& b, std::vector<CurveSegment>& out) {
  if (a.n == b.n) {
    for (int k = 0; k < a.n; ++k) push_segment(out, point_of(a.alpha, a.roots[k]), point_of(b.alpha, b.roots[k]));
    return;
  }
  const Node& few = a.n < b.n ? a : b;
  const Node& many = a.n < b.n ? b : a;
  std::array<bool, kMaxRoots> used{};
  for (int k = 0; k < few.n; ++k) {
    int best = -1;
    for (int i = 0; i < many.n; ++i)
      if (!used[i] && (best < 0 || std::abs(many.roots[i].s - few.roots[k].s) < std::abs(many.roots[best].s - few.roots[k].s)))
        best = i;
    used[best] = true;
    push_segment(out, point_of(few.alpha, few.roots[k]), point_of(many.alpha, many.roots[best]));
  }
  int pending = -1;
  for (int i = 0; i < many.n; ++i) {
    if (used[i]) continue;
    if (pending < 0) {
      pending = i;
      continue;
    }
    push_segment(out, point_of(many.alpha, many.roots[pending]), point_of(many.alpha, many.roots[i]));
    pending = -1;
  }
  if (pending >= 0) {
    const Root& r = many.roots[pending];
    CurvePoint end;
    if (exit_point(v, V, r.s < 0.5 ? 0.0 : 1.0, many.alpha, few.alpha, end)) push_segment(out, point_of(many.alpha, r), end);
  }
}

double lerp(double a, double b, double t) { return a + t * (b - a); }

CurvePoint lerp(const CurvePoint& a, const CurvePoint& b, double t) {
  return {lerp(a.alpha, b.alpha, t), lerp(a.throttle, b.throttle, t), lerp(a.elevon, b.elevon, t),
          lerp(a.pitch, b.pitch, t)};
}

/// The parameter range [t0, t1] of a segment where |elevon| <= limit; false if empty.
bool feasible_part(const CurveSegment& s, double limit, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double d = s.b.elevon - s.a.elevon;
  for (const double bound : {-limit, limit}) {
    // bound -limit: need elevon >= -limit; bound +limit: elevon <= +limit.
    const double side = bound < 0 ? 1.0 : -1.0;  // side * (elevon - bound) >= 0
    const double f0 = side * (s.a.elevon - bound);
    const double df = side * d;
    if (df == 0.0) {
      if (f0 < 0) return false;
      continue;
    }
    const double t = -f0 / df;
    if (df > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

TrimVariables as_variables(const CurvePoint& p) { return {p.alpha, p.elevon, p.throttle}; }

}  // namespace

TrimCurve trace_trim_curve(const model::Vehicle& v, double airspeed, const TrimOptions& o) {
  TrimCurve c;
  c.airspeed = airspeed;
  if (airspeed == 0.0) {  // alpha_out is undefined: the roots in s are the curve
    const Node n = node_at(v, 0.0, 0.0, o);
    for (int k = 0; k < n.n; ++k) c.segments.push_back({point_of(0.0, n.roots[k]), point_of(0.0, n.roots[k])});
    return c;
  }
  const int cells = o.curve_alpha_samples - 1;
  const double step = 2.0 * o.alpha_limit_rad / cells;
  struct Cell {
    Node a, b;
  };
  std::vector<Cell> stack;
  Node left = node_at(v, airspeed, -o.alpha_limit_rad, o);
  for (int i = 0; i < cells; ++i) {
    const double alpha = i + 1 == cells ? o.alpha_limit_rad : -o.alpha_limit_rad + step * (i + 1);
    Node right = node_at(v, airspeed, alpha, o);
    stack.push_back({left, right});
    while (!stack.empty()) {
      const Cell cell = stack.back();
      stack.pop_back();
      const double width = cell.b.alpha - cell.a.alpha;
      if (width <= o.curve_min_cell) {
        emit(v, airspeed, cell.a, cell.b, c.segments);
        continue;
      }
      const Node m = node_at(v, airspeed, cell.a.alpha + 0.5 * width, o);
      if (resolved(cell.a, m, cell.b, o.curve_tolerance)) {
        emit(v, airspeed, cell.a, m, c.segments);
        emit(v, airspeed, m, cell.b, c.segments);
      } else {
        stack.push_back({m, cell.b});  // the left half first: segments in increasing alpha
        stack.push_back({cell.a, m});
      }
    }
    left = right;
  }
  return c;
}

void curve_seeds(const TrimCurve& c, double pitch, double elevon_limit, std::vector<TrimVariables>& seeds) {
  seeds.clear();
  for (const CurveSegment& s : c.segments) {
    const double lo = std::min(s.a.pitch, s.b.pitch);
    const double hi = std::max(s.a.pitch, s.b.pitch);
    if (hi - lo <= kDegenerate ? std::abs(pitch - s.a.pitch) > kDegenerate : (pitch < lo || pitch > hi)) continue;
    const double t = hi - lo > kDegenerate ? (pitch - s.a.pitch) / (s.b.pitch - s.a.pitch) : 0.0;
    const CurvePoint p = lerp(s.a, s.b, t);
    if (std::abs(p.elevon) <= elevon_limit + kElevonMargin) seeds.push_back(as_variables(p));
  }
}

std::vector<std::pair<double, double>> feasible_pitch(const TrimCurve& c, double elevon_limit) {
  std::vector<std::pair<double, double>> parts;
  for (const CurveSegment& s : c.segments) {
    double t0, t1;
    if (!feasible_part(s, elevon_limit, t0, t1)) continue;
    const double p0 = lerp(s.a.pitch, s.b.pitch, t0);
    const double p1 = lerp(s.a.pitch, s.b.pitch, t1);
    parts.emplace_back(std::min(p0, p1), std::max(p0, p1));
  }
  std::sort(parts.begin(), parts.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& p : parts) {
    if (!merged.empty() && p.first <= merged.back().second) merged.back().second = std::max(merged.back().second, p.second);
    else merged.push_back(p);
  }
  return merged;
}

std::array<TrimVariables, 2> nearest_on_curve(const TrimCurve& c, double pitch, double elevon_limit) {
  std::array<TrimVariables, 2> out{TrimVariables{0.0, 0.0, 0.5}, TrimVariables{0.0, 0.0, 0.5}};
  double best_feasible = std::numeric_limits<double>::infinity();
  double best_any = best_feasible;
  for (const CurveSegment& s : c.segments) {
    for (const CurvePoint* p : {&s.a, &s.b})
      if (const double d = std::abs(p->pitch - pitch); d < best_any) {
        best_any = d;
        out[1] = as_variables(*p);
      }
    double t0, t1;
    if (!feasible_part(s, elevon_limit, t0, t1)) continue;
    for (const double t : {t0, t1}) {
      const CurvePoint p = lerp(s.a, s.b, t);
      if (const double d = std::abs(p.pitch - pitch); d < best_feasible) {
        best_feasible = d;
        out[0] = as_variables(p);
      }
    }
  }
  return out;
}

}  // namespace tailsweep::engine::internal
