// Parameter derivatives of a transition's set-up (setup_sensitivity.hpp).
#include "setup_sensitivity.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "trim_partials.hpp"

namespace tailsweep::engine::internal {
namespace {

constexpr int kP = model::kParameterCount;
using ParameterRow = Eigen::Matrix<double, 1, kP>;

void fill_nan(SetupDerivatives& d) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  d.thrust0.fill(nan);
  d.elevon0.fill(nan);
  for (auto& t : d.target) t.fill(nan);
}

/// Index of the mass in the parameter table.
int mass_index() {
  const auto table = model::parameter_table();
  for (std::size_t j = 0; j < table.size(); ++j)
    if (table[j].member == &model::Vehicle::m) return static_cast<int>(j);
  return -1;
}

/// Start actuators: elevon and thrust of the start trim, by least squares
/// (in hover the perturbed residual need not vanish exactly at theta0: the
/// trim engine accepts a residual within its trim threshold there).
void start_derivatives(const model::Vehicle& v, const TransitionSetup::Trim& t, SetupDerivatives& d) {
  const TrimPartials r = trim_partials(v, t.airspeed, t.pitch, t.root);
  const Eigen::Matrix3d ry = r.state.leftCols<3>();
  const Eigen::Matrix<double, 3, kP> dy = ry.completeOrthogonalDecomposition().solve(-r.parameters);
  const auto g = trim_thrust(trim_seeded(v, t.airspeed, t.root)).derivatives();
  ParameterRow dthrust = g.tail<kP>().transpose();
  for (int k = 0; k < 3; ++k) dthrust += g[k] * dy.row(k);
  for (int j = 0; j < kP; ++j) {
    d.thrust0[j] = dthrust[j];
    d.elevon0[j] = dy(1, j);
  }
}

/// Level-flight target: (alpha_out, elevon, throttle, theta) along
/// theta - alpha_out = -pi/2; u = V sin alpha_out, w = -V cos alpha_out.
bool level_derivatives(const model::Vehicle& v, const TransitionSetup::Trim& t, SetupDerivatives& d) {
  const TrimPartials r = trim_partials(v, t.airspeed, t.pitch, t.root);
  const double weight = v.m * model::kGravity;
  Eigen::Matrix4d j = Eigen::Matrix4d::Zero();
  j.topLeftCorner<3, 3>() = r.state.leftCols<3>();
  j(0, 3) = -weight * std::cos(t.pitch);  // R = [X_a - W sin theta, Z_a - T + W cos theta, M_a]
  j(1, 3) = -weight * std::sin(t.pitch);
  j(3, 0) = -1.0;
  j(3, 3) = 1.0;
  Eigen::Matrix<double, 4, kP> rhs = Eigen::Matrix<double, 4, kP>::Zero();
  rhs.topRows<3>() = -r.parameters;
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(j);
  if (!(svd.singularValues()[3] > 1e-12 * svd.singularValues()[0])) return false;
  const Eigen::Matrix<double, 4, kP> dy = j.fullPivLu().solve(rhs);
  const double V = t.airspeed, a = t.root.alpha_out;
  for (int k = 0; k < kP; ++k) {
    d.target[k][model::kU] = V * std::cos(a) * dy(0, k);
    d.target[k][model::kW] = V * std::sin(a) * dy(0, k);
    d.target[k][model::kTheta] = dy(3, k);
  }
  return true;
}

}  // namespace

SetupDerivatives setup_derivatives(const model::Vehicle& v, const TransitionSetup& s) {
  SetupDerivatives d;
  if (s.start_trim) {
    start_derivatives(v, *s.start_trim, d);
  } else if (const int m = mass_index(); m >= 0) {
    d.thrust0[m] = model::kGravity;  // thrust0 = m g
  }
  if (s.level_trim && !level_derivatives(v, *s.level_trim, d)) fill_nan(d);
  return d;
}

TransitionSetup moved_setup(const TransitionSetup& s, const SetupDerivatives& d, std::size_t j, double delta) {
  TransitionSetup out = s;
  out.thrust0 += delta * d.thrust0[j];
  out.elevon0 += delta * d.elevon0[j];
  for (int i = 0; i < model::kStateSize; ++i) out.target[i] += delta * d.target[j][i];
  return out;
}

}  // namespace tailsweep::engine::internal
