// Sensitivities of the corridor's interval ends and of trims to the vehicle
// parameters (sensitivity.hpp): the trim residual's exact partials
// (trim_partials.hpp), then one small linear solve.
#include "tailsweep/engine/sensitivity.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "tailsweep/model/parameter_ad.hpp"
#include "trim_partials.hpp"

namespace tailsweep::engine {
namespace {

constexpr int kP = model::kParameterCount;
using Row = std::array<double, kP>;
using internal::trim_partials;

/// Per struct unit to per file unit, NaN throughout if anything is not finite.
Row to_file_units(const Eigen::Matrix<double, 1, kP>& d) {
  Row out;
  const auto table = model::parameter_table();
  const bool finite = d.allFinite();
  for (int j = 0; j < kP; ++j)
    out[j] = finite ? d[j] * model::struct_per_file_unit(table[j]) : std::numeric_limits<double>::quiet_NaN();
  return out;
}

Row nan_row() {
  Row out;
  out.fill(std::numeric_limits<double>::quiet_NaN());
  return out;
}

/// Whether the square matrix is too close to singular for a derivative
/// worth reporting (reciprocal condition number below 1e-12).
template <class M>
bool singular(const M& a) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(a);
  const auto& s = svd.singularValues();
  return !(s[2] > 1e-12 * s[0]);
}

}  // namespace

std::array<double, model::kParameterCount> end_sensitivity(const model::Vehicle& v, double pitch_rad,
                                                           const EndPoint& end) {
  if (end.kind == EndKind::kUnresolved) return nan_row();
  const internal::TrimPartials d = trim_partials(v, end.airspeed, pitch_rad, end.trim);
  if (end.kind == EndKind::kBound) {
    // Unknowns z = (V, the two free variables): J_z dz/dp = -R_p.
    Eigen::Matrix3d jz;
    jz.col(0) = d.state.col(3);
    for (int k = 0, c = 1; k < 3; ++k)
      if (k != end.bound) jz.col(c++) = d.state.col(k);
    if (singular(jz)) return nan_row();
    const Eigen::Matrix<double, 3, kP> dz = jz.partialPivLu().solve(-d.parameters);
    return to_file_units(dz.row(0));
  }
  // A fold: w' R_y = 0, so w' (R_V dV + R_p dp) = 0 along the fold.
  const Eigen::Matrix3d ry = d.state.leftCols<3>();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(ry, Eigen::ComputeFullU);
  const Eigen::Vector3d w = svd.matrixU().col(2);
  const double rate = w.dot(d.state.col(3));
  if (!(std::abs(rate) > 1e-12 * d.state.col(3).norm())) return nan_row();
  return to_file_units(-(w.transpose() * d.parameters) / rate);
}

std::array<std::array<double, model::kParameterCount>, 3> trim_sensitivity(const model::Vehicle& v,
                                                                           double airspeed_mps, double pitch_rad,
                                                                           const TrimVariables& trim) {
  const internal::TrimPartials d = trim_partials(v, airspeed_mps, pitch_rad, trim);
  const Eigen::Matrix3d ry = d.state.leftCols<3>();
  if (singular(ry)) return {nan_row(), nan_row(), nan_row()};
  const Eigen::Matrix<double, 3, kP> dy = ry.partialPivLu().solve(-d.parameters);
  // T = s T_max(V cos alpha_out; p): through alpha_out, s and p.
  const auto g = internal::trim_thrust(internal::trim_seeded(v, airspeed_mps, trim)).derivatives();
  Eigen::Matrix<double, 1, kP> dthrust = g.tail<kP>().transpose();
  for (int k = 0; k < 3; ++k) dthrust += g[k] * dy.row(k);
  return {to_file_units(dy.row(0)), to_file_units(dy.row(1)), to_file_units(dthrust)};
}

}  // namespace tailsweep::engine
