// Classification loop, random starts and result assembly shared by the
// fast and paper trim methods.
#include "trim_search.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "tailsweep/model/aerodynamics.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "tailsweep/model/splitmix.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine::internal {
namespace {

using model::splitmix64;

double unit_draw(std::uint64_t& state) {
  state = splitmix64(state);
  return static_cast<double>(state >> 11) * 0x1.0p-53;
}

}  // namespace

std::uint64_t point_seed(std::uint64_t seed, std::uint64_t point, int k) {
  return splitmix64(splitmix64(splitmix64(seed) ^ point) ^ static_cast<std::uint64_t>(k));
}

TrimVariables random_start(const TrimBox& box, std::uint64_t seed, std::uint64_t point, int k) {
  std::uint64_t s = point_seed(seed, point, k);
  TrimVariables x;
  x.alpha_out = box.lower.alpha_out + unit_draw(s) * (box.upper.alpha_out - box.lower.alpha_out);
  x.elevon = box.lower.elevon + unit_draw(s) * (box.upper.elevon - box.lower.elevon);
  x.throttle = box.lower.throttle + unit_draw(s) * (box.upper.throttle - box.lower.throttle);
  return x;
}

TrimPoint make_point(const model::Vehicle& v, double airspeed, double pitch, const NewtonResult& r,
                     TrimStatus status, std::int32_t iterations) {
  TrimPoint p;
  p.status = status;
  p.iterations = iterations;
  p.residual = r.J;
  if (status != TrimStatus::kTrimmed) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    p.alpha_out = p.alpha_in = p.elevon = p.thrust = p.flight_path = kNaN;
    return p;
  }
  const double u = airspeed * std::sin(r.x.alpha_out);
  const double w = -airspeed * std::cos(r.x.alpha_out);
  p.thrust = r.x.throttle * model::thrust_limit(v, -w);
  const model::AeroLoads<double> a = model::aero_loads(v, u, w, 0.0, p.thrust, r.x.elevon);
  // At rest alpha_out is undefined (the residual does not depend on it): 0.
  p.alpha_out = airspeed == 0.0 ? 0.0 : r.x.alpha_out;
  p.alpha_in = a.in.alpha;
  p.elevon = r.x.elevon;
  p.flight_path = pitch + 0.5 * std::numbers::pi - p.alpha_out;
  return p;
}

}  // namespace tailsweep::engine::internal
