// The `paper` trim method: as the paper, an evolutionary global search over
// the box (NLopt's ESCH evolution strategy, seeded per point and try) whose best
// distinct points start a Newton polish, repeated while J stays between the thresholds. Once a
// root is found, the search is repeated on the box |alpha_out| < |root| so
// that the stored root follows the same smallest-|alpha_out| rule as `fast`.
#include "trim_paper.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include <nlopt.hpp>

#include "damped_newton.hpp"
#include "trim_search.hpp"

namespace tailsweep::engine::internal {
namespace {

/// The best, mutually distinct points a global search has evaluated: the
/// Newton polish starts from each, not only from the single best, because
/// the best is often in the stalled-flow valley next to the root's basin.
class Elite {
 public:
  static constexpr std::size_t kSize = 6;

  void offer(const TrimVariables& x, double J) {
    for (Entry& e : points_)
      if (close(e.x, x)) {
        if (J < e.J) e = {x, J};
        return;
      }
    if (points_.size() < kSize) {
      points_.push_back({x, J});
      return;
    }
    auto worst = std::max_element(points_.begin(), points_.end(), [](const Entry& a, const Entry& b) { return a.J < b.J; });
    if (J < worst->J) *worst = {x, J};
  }

  std::vector<TrimVariables> best_first() const {
    std::vector<Entry> sorted = points_;
    std::sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) { return a.J < b.J; });
    std::vector<TrimVariables> out;
    for (const Entry& e : sorted) out.push_back(e.x);
    return out;
  }

 private:
  struct Entry {
    TrimVariables x;
    double J;
  };
  static bool close(const TrimVariables& a, const TrimVariables& b) {
    constexpr double kAlpha = 0.035, kElevon = 0.035, kThrottle = 0.05;  // rad, rad, -
    return std::abs(a.alpha_out - b.alpha_out) < kAlpha && std::abs(a.elevon - b.elevon) < kElevon &&
           std::abs(a.throttle - b.throttle) < kThrottle;
  }
  std::vector<Entry> points_;
};

struct Problem {
  const model::Vehicle* v;
  double airspeed;
  double pitch;
  Elite elite;
};

double objective(unsigned /*n*/, const double* x, double* /*grad*/, void* data) {
  auto* p = static_cast<Problem*>(data);
  const TrimVariables vars{x[0], x[1], x[2]};
  const std::array<double, 3> r = trim_residual(*p->v, p->airspeed, p->pitch, vars);
  const double J = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  if (!std::isfinite(J)) return std::numeric_limits<double>::max();
  p->elite.offer(vars, J);
  return J;
}

/// One global search on `box`, then the damped-Newton polish from each of
/// its elite points; returns the preferred root if one polishes, else the
/// lowest J reached.
NewtonResult global_then_newton(const model::Vehicle& v, double airspeed, double pitch, const TrimBox& box,
                                const TrimOptions& o, std::uint64_t seed) {
  Problem p{&v, airspeed, pitch, {}};
  nlopt::opt opt(nlopt::GN_ESCH, 3);
  opt.set_lower_bounds({box.lower.alpha_out, box.lower.elevon, box.lower.throttle});
  opt.set_upper_bounds({box.upper.alpha_out, box.upper.elevon, box.upper.throttle});
  opt.set_min_objective(objective, &p);
  opt.set_maxeval(o.paper_max_evaluations);
  opt.set_stopval(o.polish_tolerance);
  if (o.paper_population > 0) opt.set_population(static_cast<unsigned>(o.paper_population));
  nlopt::srand(seed);
  std::vector<double> x{0.5 * (box.lower.alpha_out + box.upper.alpha_out),
                        0.5 * (box.lower.elevon + box.upper.elevon), 0.5};
  double J = 0;
  try {
    opt.optimize(x, J);
  } catch (const nlopt::roundoff_limited&) {
    // keeps the best point found so far
  }
  NewtonResult best;
  best.J = std::numeric_limits<double>::infinity();
  int iterations = 0;
  for (const TrimVariables& start : p.elite.best_first()) {
    const NewtonResult r = damped_newton(v, airspeed, pitch, box, start, o.polish_tolerance, o.newton_max_iterations);
    iterations += r.iterations;
    const bool root = r.finite && r.J < o.polish_tolerance;
    const bool best_root = best.J < o.polish_tolerance;
    if (root ? (!best_root || preferred_root(r.x, best.x)) : (!best_root && r.finite && r.J < best.J)) best = r;
  }
  best.iterations = iterations;
  return best;
}

}  // namespace

TrimPoint trim_point_paper(const model::Vehicle& v, double airspeed, double pitch,
                           const TrimOptions& o, std::uint64_t point_index) {
  TrimBox box = trim_box(o);
  std::int32_t iterations = 0;
  int draw = 0;
  const auto attempt = [&](int) {
    return global_then_newton(v, airspeed, pitch, box, o, point_seed(o.seed, point_index, draw++));
  };
  NewtonResult best;
  TrimStatus status = classify(o, attempt, best, iterations);
  // Look for a root of smaller |alpha_out| on the narrowed box; a few
  // searches that find none end the narrowing.
  constexpr double kNarrowing = 1e-3;  // rad
  constexpr int kNarrowTries = 3;
  bool narrowed = status == TrimStatus::kTrimmed;
  while (narrowed && std::abs(best.x.alpha_out) > kNarrowing) {
    box.upper.alpha_out = std::abs(best.x.alpha_out) - kNarrowing;
    box.lower.alpha_out = -box.upper.alpha_out;
    narrowed = false;
    for (int k = 0; k < kNarrowTries && !narrowed; ++k) {
      const NewtonResult r = attempt(k);
      iterations += r.iterations;
      if (r.finite && r.J < o.polish_tolerance && preferred_root(r.x, best.x)) {
        best = r;
        narrowed = true;
      }
    }
  }
  TrimPoint point = make_point(v, airspeed, pitch, best, status, iterations);
  point.roots = status == TrimStatus::kTrimmed ? 1 : 0;  // the search does not enumerate roots
  return point;
}

}  // namespace tailsweep::engine::internal
