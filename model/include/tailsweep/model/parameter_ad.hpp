// Forward-mode AD with respect to the vehicle's parameters: a vehicle whose
// parameters are AD scalars seeded in chosen derivative slots, so that the
// templated model (aerodynamics, propulsion, dynamics) yields derivatives
// with respect to them. The plain model path (BasicVehicle<double>) is
// untouched by it.
#pragma once

#include <array>
#include <numbers>

#include "tailsweep/model/autodiff.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::model {

/// `v` with parameter i of parameter_table() seeded in derivative slot
/// `offset + i` of Dual<N> (derivatives per struct unit: rad for angles).
template <int N>
BasicVehicle<Dual<N>> parameter_seeded(const Vehicle& v, int offset) {
  static_assert(N >= kParameterCount, "the derivative vector cannot hold every parameter");
  std::array<double, kParameterCount> values{};
  for_each_parameter(v, [&](int i, double x) { values[i] = x; });
  BasicVehicle<Dual<N>> out;
  for_each_parameter(out, [&](int i, Dual<N>& x) { x = Dual<N>(values[i], N, offset + i); });
  return out;
}

/// Struct units per file unit of a parameter (pi/180 for an angle given in
/// degrees, else 1): a derivative per struct unit times this is one per
/// file unit.
inline double struct_per_file_unit(const ParameterInfo& p) { return p.degrees ? std::numbers::pi / 180.0 : 1.0; }

}  // namespace tailsweep::model
