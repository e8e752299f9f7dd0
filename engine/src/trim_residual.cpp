// Double and exact-Jacobian (forward-mode AD) evaluations of the trim residual.
#include "tailsweep/model/autodiff.hpp"

#include "tailsweep/engine/trim.hpp"
#include "trim_residual.hpp"

namespace tailsweep::engine {

std::array<double, 3> trim_residual(const model::Vehicle& v, double airspeed_mps, double pitch_rad,
                                    const TrimVariables& x) {
  return internal::trim_residual_t(v, airspeed_mps, pitch_rad, x.alpha_out, x.elevon, x.throttle);
}

void trim_residual_jacobian(const model::Vehicle& v, double airspeed_mps, double pitch_rad,
                            const TrimVariables& x, std::array<double, 3>& r,
                            std::array<std::array<double, 3>, 3>& jac) {
  using Ad = model::Dual<3>;
  const Ad a(x.alpha_out, 3, 0);
  const Ad de(x.elevon, 3, 1);
  const Ad s(x.throttle, 3, 2);
  const std::array<Ad, 3> res = internal::trim_residual_t(v, airspeed_mps, pitch_rad, a, de, s);
  for (int i = 0; i < 3; ++i) {
    r[i] = res[i].value();
    const auto& d = res[i].derivatives();
    for (int j = 0; j < 3; ++j) jac[i][j] = d.size() > j ? d[j] : 0.0;
  }
}

}  // namespace tailsweep::engine
