// The `paper` trim method: as the paper, an evolutionary global search over
// the box (NLopt's ESCH evolution strategy, seeded per point and try) whose best point starts
// a Newton polish, repeated while J stays between the thresholds. Once a
// root is found, the search is repeated on the box |alpha_out| < |root| so
// that the stored root follows the same smallest-|alpha_out| rule as `fast`.
#include "trim_paper.hpp"

#include <cmath>
#include <exception>
#include <limits>

#include <nlopt.hpp>

#include "damped_newton.hpp"
#include "trim_search.hpp"

namespace tailsweep::engine::internal {
namespace {

struct Problem {
  const model::Vehicle* v;
  double airspeed;
  double pitch;
};

double objective(unsigned /*n*/, const double* x, double* /*grad*/, void* data) {
  const auto* p = static_cast<const Problem*>(data);
  const std::array<double, 3> r = trim_residual(*p->v, p->airspeed, p->pitch, {x[0], x[1], x[2]});
  const double J = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  return std::isfinite(J) ? J : std::numeric_limits<double>::max();
}

/// One global search on `box` followed by the damped-Newton polish.
NewtonResult global_then_newton(const Problem& p, const TrimBox& box, const TrimOptions& o,
                                std::uint64_t seed) {
  nlopt::opt opt(nlopt::GN_ESCH, 3);
  opt.set_lower_bounds({box.lower.alpha_out, box.lower.elevon, box.lower.throttle});
  opt.set_upper_bounds({box.upper.alpha_out, box.upper.elevon, box.upper.throttle});
  opt.set_min_objective(objective, const_cast<Problem*>(&p));
  opt.set_maxeval(o.paper_max_evaluations);
  opt.set_stopval(o.trim_threshold * 1e-3);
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
  return damped_newton(*p.v, p.airspeed, p.pitch, box, {x[0], x[1], x[2]}, o.polish_tolerance,
                       o.newton_max_iterations);
}

}  // namespace

TrimPoint trim_point_paper(const model::Vehicle& v, double airspeed, double pitch,
                           const TrimOptions& o, std::uint64_t point_index) {
  const Problem p{&v, airspeed, pitch};
  TrimBox box = trim_box(o);
  std::int32_t iterations = 0;
  int draw = 0;
  const auto attempt = [&](int) { return global_then_newton(p, box, o, point_seed(o.seed, point_index, draw++)); };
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
  return make_point(v, airspeed, pitch, best, status, iterations);
}

}  // namespace tailsweep::engine::internal
