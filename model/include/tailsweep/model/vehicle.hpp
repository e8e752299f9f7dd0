// Vehicle parameters of the longitudinal tail-sitter model (docs/model.md
// section 7) and their JSON form. Inside the program every angle is in
// radians and every quantity in SI; the JSON file uses the symbols of the
// table as keys, in the table's units (angles in degrees).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace tailsweep::model {

/// Parameters of one vehicle, as values of the scalar T: double, or a
/// forward-mode AD scalar where derivatives with respect to the parameters
/// are taken (see parameter_seeded). Defaults are the calibrated reference
/// vehicle.
template <class T>
struct BasicVehicle {
  T m = 0.87;          ///< mass, kg
  T Iyy = 0.012;       ///< pitch inertia, kg m^2
  T S = 0.16;          ///< wing area, m^2
  T c = 0.20;          ///< mean chord, m
  T f_in = 0.45;       ///< wing fraction washed by the slipstreams, -
  T D = 0.254;         ///< propeller diameter (each of two), m
  T k_w = 1.0;         ///< slipstream development at the wing, -
  T rho = 1.225;       ///< air density, kg/m^3
  T CL0 = 0.0;         ///< zero-alpha lift coefficient, -
  T CLa = 3.5;         ///< lift slope, 1/rad
  T alpha_0 = 0.2617993877991494;  ///< stall angle, rad (15 deg)
  T M_s = 40.0;        ///< stall blending sharpness, 1/rad
  T CD0 = 0.02;        ///< zero-lift drag coefficient, -
  T CDa = 0.15;        ///< drag slope, 1/rad
  T CD90 = 1.2;        ///< flat-plate drag coefficient, -
  T Cm0 = 0.0;         ///< zero-alpha moment coefficient, -
  T Cma = -0.3;        ///< moment slope, 1/rad
  T Cmq = -8.0;        ///< pitch damping, - (nondimensional)
  T CLde = 0.4;        ///< elevon lift effectiveness, 1/rad
  T Cmde = -0.45;      ///< elevon moment effectiveness, 1/rad
  T T_static = 7.1;    ///< static thrust per propeller, N
  T T_cap = 6.25;      ///< motor cap per propeller, N
  T V_zero = 26.5;     ///< axial inflow of zero thrust, m/s
  T p_T = 1.3;         ///< thrust fall-off exponent, -
  T w_T = 15.0;        ///< motor bandwidth, rad/s
  T w_de = 25.0;       ///< elevon bandwidth, rad/s
  T tau = 0.025;       ///< input delay of the `delay` actuator mode, s
};

/// The vehicle of the plain (double) model.
using Vehicle = BasicVehicle<double>;

/// Number of vehicle parameters (the rows of parameter_table()).
inline constexpr int kParameterCount = 27;

/// Calls f(i, parameter) for every parameter of `v` (a BasicVehicle, const
/// or not), i = 0 .. kParameterCount-1 in the order of parameter_table();
/// values in the struct's units (angles in rad).
template <class V, class F>
constexpr void for_each_parameter(V& v, F&& f) {
  int i = 0;
  for (auto* p : {&v.m,    &v.Iyy,     &v.S,    &v.c,    &v.f_in,   &v.D,        &v.k_w,   &v.rho,    &v.CL0,
                  &v.CLa,  &v.alpha_0, &v.M_s,  &v.CD0,  &v.CDa,    &v.CD90,     &v.Cm0,   &v.Cma,    &v.Cmq,
                  &v.CLde, &v.Cmde,    &v.T_static, &v.T_cap, &v.V_zero, &v.p_T, &v.w_T,   &v.w_de,   &v.tau})
    f(i++, *p);
}

/// One row of the parameter table: JSON key (the model symbol), unit as
/// written in files, accepted range (in file units) and where it lives.
struct ParameterInfo {
  std::string_view key;
  std::string_view unit;       ///< UDUNITS spelling, file units
  std::string_view meaning;
  double Vehicle::*member;
  bool degrees;                ///< stored in radians, written in degrees
  double lower;                ///< accepted range in file units
  double upper;
  bool lower_open;             ///< true: value must be > lower (else >=)
  bool upper_open;
  bool nonzero;                ///< additionally reject exactly zero
};

/// All parameters, in the order of docs/model.md section 7.
std::span<const ParameterInfo> parameter_table();

/// Looks a parameter up by its symbol; nullptr if unknown.
const ParameterInfo* find_parameter(std::string_view key);

/// Human-readable accepted range, e.g. "(0, inf)" or "[0, 1]".
std::string accepted_range(const ParameterInfo& p);

/// Value of a parameter in file units (degrees for angles).
double get_file_value(const Vehicle& v, const ParameterInfo& p);

/// Sets a parameter from a value in file units after checking its range.
/// Throws std::invalid_argument naming the key and the accepted range.
void set_file_value(Vehicle& v, const ParameterInfo& p, double value,
                    std::string_view context = "vehicle");

/// Builds a vehicle from a JSON object: keys left out keep `base`'s values.
/// Rejects unknown keys, non-numbers and out-of-range values with a message
/// naming the key (prefixed with `context`) and the accepted range.
Vehicle vehicle_from_json(const nlohmann::json& j, const Vehicle& base = {},
                          std::string_view context = "vehicle");

/// Reads a vehicle JSON file (see vehicle_from_json). Throws on I/O errors.
Vehicle load_vehicle(const std::string& path);

/// Every parameter of `v`, keyed by symbol, in file units, in table order.
nlohmann::ordered_json vehicle_to_json(const Vehicle& v);

}  // namespace tailsweep::model
