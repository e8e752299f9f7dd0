// Trims the reference vehicle at hover (V = 0, theta = 0): the thrust must
// carry the weight plus the drag of the wing in the slipstream, within the
// static thrust limit, and the elevon stay at zero (the flow is symmetric).
// Exit 0 if so.
#include <cmath>
#include <cstdio>
#include <string>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "tailsweep/model/units.hpp"

int main() {
  const tailsweep::model::Vehicle v;
  const tailsweep::engine::TrimPoint p = tailsweep::engine::trim_point(v, 0.0, 0.0, {});
  const double weight = v.m * tailsweep::model::kGravity;
  std::printf("hover trim: status %s, thrust %.6f N (weight %.6f N), elevon %.3g rad\n",
              std::string(tailsweep::to_string(p.status)).c_str(), p.thrust, weight, p.elevon);
  const bool ok = p.status == tailsweep::engine::TrimStatus::kTrimmed && p.thrust > weight &&
                  p.thrust <= tailsweep::model::static_thrust_limit(v) && std::abs(p.elevon) < 1e-9;
  return ok ? 0 : 1;
}
