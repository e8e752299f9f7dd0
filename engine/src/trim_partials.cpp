// Exact partials of the trim residual (trim_partials.hpp).
#include "trim_partials.hpp"

#include "tailsweep/model/parameter_ad.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "trim_residual.hpp"

namespace tailsweep::engine::internal {

TrimSeeded trim_seeded(const model::Vehicle& v, double airspeed_mps, const TrimVariables& x) {
  return {model::parameter_seeded<kTrimSlots>(v, 4), TrimAd(x.alpha_out, kTrimSlots, 0),
          TrimAd(x.elevon, kTrimSlots, 1), TrimAd(x.throttle, kTrimSlots, 2), TrimAd(airspeed_mps, kTrimSlots, 3)};
}

TrimPartials trim_partials(const model::Vehicle& v, double airspeed_mps, double pitch_rad, const TrimVariables& x) {
  const TrimSeeded s = trim_seeded(v, airspeed_mps, x);
  const std::array<TrimAd, 3> r = trim_residual_t(s.vehicle, s.airspeed, pitch_rad, s.alpha, s.elevon, s.throttle);
  TrimPartials out;
  for (int i = 0; i < 3; ++i) {
    out.state.row(i) = r[i].derivatives().head<4>().transpose();
    out.parameters.row(i) = r[i].derivatives().tail<model::kParameterCount>().transpose();
  }
  return out;
}

TrimAd trim_thrust(const TrimSeeded& s) {
  using std::cos;
  return s.throttle * model::thrust_limit(s.vehicle, TrimAd(s.airspeed * cos(s.alpha)));
}

}  // namespace tailsweep::engine::internal
