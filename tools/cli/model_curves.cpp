#include "model_curves.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "tailsweep/model/actuators.hpp"
#include "tailsweep/model/aerodynamics.hpp"
#include "tailsweep/model/propulsion.hpp"

namespace tailsweep::cli {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr int kAlphaSamples = 721;      // every 0.5 degree over (-180, 180)
constexpr int kInflowSamples = 301;     // every 0.1 m/s over [0, 30]
constexpr double kInflowMax = 30.0;     // m/s
constexpr double kStepDuration = 0.4;   // s
constexpr double kStepTime = 0.05;      // s
constexpr double kStepDt = 1e-3;        // s, RK4 step of the lag responses
constexpr double kElevonStep = 25.0;    // degree

/// Realised value of one channel under `mode` for a step command `c` at kStepTime.
std::vector<double> step_response(const model::Vehicle& v, model::ActuatorMode mode, double c, bool thrust,
                                  const std::vector<double>& time) {
  const auto command = [&](double t) {
    const double value = t >= kStepTime ? c : 0.0;
    return model::Actuators<double>{thrust ? value : 0.0, thrust ? 0.0 : value};
  };
  std::vector<double> out;
  out.reserve(time.size());
  model::Actuators<double> realised{0.0, 0.0};
  for (double t : time) {
    model::Actuators<double> now = realised;
    if (mode == model::ActuatorMode::kIdeal) now = command(t);
    // delay: the command of tau seconds earlier (zero before the step, so also before t = tau)
    if (mode == model::ActuatorMode::kDelay) now = command(t - v.tau);
    out.push_back(thrust ? now.thrust : now.elevon);
    if (mode == model::ActuatorMode::kLag) {  // RK4 over [t, t + dt] of the lag rates
      const auto rate = [&](double s, const model::Actuators<double>& r) { return model::lag_rates(v, r, command(s)); };
      const auto add = [](const model::Actuators<double>& a, const model::Actuators<double>& k, double h) {
        return model::Actuators<double>{a.thrust + h * k.thrust, a.elevon + h * k.elevon};
      };
      const double h = kStepDt;
      const auto k1 = rate(t, realised);
      const auto k2 = rate(t + h / 2, add(realised, k1, h / 2));
      const auto k3 = rate(t + h / 2, add(realised, k2, h / 2));
      const auto k4 = rate(t + h, add(realised, k3, h));
      realised = {realised.thrust + h / 6 * (k1.thrust + 2 * k2.thrust + 2 * k3.thrust + k4.thrust),
                  realised.elevon + h / 6 * (k1.elevon + 2 * k2.elevon + 2 * k3.elevon + k4.elevon)};
    }
  }
  return out;
}

}  // namespace

nlohmann::ordered_json model_curves(const model::Vehicle& v) {
  nlohmann::ordered_json j;
  std::vector<double> alpha, cl, cd, cm, sigma;
  for (int i = 0; i < kAlphaSamples; ++i) {
    const double a_deg = -180.0 + 360.0 * i / (kAlphaSamples - 1);
    const double a = a_deg * kDegree;
    const double s = model::stall_blend(v, a);
    alpha.push_back(a_deg);
    sigma.push_back(s);
    cl.push_back(model::lift_coefficient_clean(v, a, s));
    cd.push_back(model::drag_coefficient(v, a, s));
    cm.push_back(v.Cm0 + v.Cma * std::sin(a));  // eq. 3.4 at zero elevon
  }
  j["alpha"] = alpha;
  j["CL"] = cl;
  j["CD"] = cd;
  j["Cm"] = cm;
  j["sigma"] = sigma;
  std::vector<double> inflow, limit;
  for (int i = 0; i < kInflowSamples; ++i) {
    inflow.push_back(kInflowMax * i / (kInflowSamples - 1));
    limit.push_back(model::thrust_limit(v, inflow.back()));
  }
  j["axial_inflow"] = inflow;
  j["thrust_limit"] = limit;

  std::vector<double> time;
  for (double t = 0.0; t <= kStepDuration + 1e-12; t += kStepDt) time.push_back(t);
  nlohmann::ordered_json step;
  step["time"] = time;
  step["t_step"] = kStepTime;
  step["thrust_command"] = 2.0 * v.T_cap;
  step["elevon_command"] = kElevonStep;
  for (auto mode : {model::ActuatorMode::kIdeal, model::ActuatorMode::kLag, model::ActuatorMode::kDelay}) {
    const std::string name(tailsweep::to_string(mode));
    step[name]["thrust"] = step_response(v, mode, 2.0 * v.T_cap, true, time);
    std::vector<double> elevon = step_response(v, mode, kElevonStep * kDegree, false, time);
    for (double& e : elevon) e /= kDegree;
    step[name]["elevon"] = elevon;
  }
  j["step"] = step;
  j["units"] = {{"alpha", "degree"}, {"CL", "1"}, {"CD", "1"}, {"Cm", "1"}, {"sigma", "1"},
                {"axial_inflow", "m s-1"}, {"thrust_limit", "N"}, {"time", "s"}, {"thrust", "N"},
                {"elevon", "degree"}};
  return j;
}

}  // namespace tailsweep::cli
