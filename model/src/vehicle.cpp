// Parameter table, range checks and JSON conversion of the vehicle.
#include "tailsweep/model/vehicle.hpp"

#include "tailsweep/model/json_file.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "tailsweep/model/units.hpp"

namespace tailsweep::model {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// key, unit, meaning, member, degrees, lower, upper, lower_open, upper_open, nonzero
constexpr std::array<ParameterInfo, kParameterCount> kTable{{
    {"m", "kg", "mass", &Vehicle::m, false, 0, kInf, true, true, false},
    {"Iyy", "kg m2", "pitch inertia", &Vehicle::Iyy, false, 0, kInf, true, true, false},
    {"S", "m2", "wing area", &Vehicle::S, false, 0, kInf, true, true, false},
    {"c", "m", "mean chord", &Vehicle::c, false, 0, kInf, true, true, false},
    {"f_in", "1", "wing fraction in the slipstream", &Vehicle::f_in, false, 0, 1, false, false, false},
    {"D", "m", "propeller diameter", &Vehicle::D, false, 0, kInf, true, true, false},
    {"k_w", "1", "slipstream development at the wing", &Vehicle::k_w, false, 0, 1, false, false, false},
    {"rho", "kg m-3", "air density", &Vehicle::rho, false, 0, kInf, true, true, false},
    {"CL0", "1", "zero-alpha lift coefficient", &Vehicle::CL0, false, -kInf, kInf, true, true, false},
    {"CLa", "rad-1", "lift slope", &Vehicle::CLa, false, 0, kInf, true, true, false},
    {"alpha_0", "degree", "stall angle", &Vehicle::alpha_0, true, 0, 90, true, true, false},
    {"M_s", "rad-1", "stall sharpness", &Vehicle::M_s, false, 0, kInf, true, true, false},
    {"CD0", "1", "zero-lift drag coefficient", &Vehicle::CD0, false, 0, kInf, false, true, false},
    {"CDa", "rad-1", "drag slope", &Vehicle::CDa, false, 0, kInf, false, true, false},
    {"CD90", "1", "flat-plate drag coefficient", &Vehicle::CD90, false, 0, kInf, false, true, false},
    {"Cm0", "1", "zero-alpha moment coefficient", &Vehicle::Cm0, false, -kInf, kInf, true, true, false},
    {"Cma", "rad-1", "moment slope", &Vehicle::Cma, false, -kInf, kInf, true, true, false},
    {"Cmq", "1", "pitch damping", &Vehicle::Cmq, false, -kInf, 0, true, false, false},
    {"CLde", "rad-1", "elevon lift effectiveness", &Vehicle::CLde, false, -kInf, kInf, true, true, false},
    {"Cmde", "rad-1", "elevon moment effectiveness", &Vehicle::Cmde, false, -kInf, kInf, true, true, true},
    {"T_static", "N", "static thrust per propeller", &Vehicle::T_static, false, 0, kInf, true, true, false},
    {"T_cap", "N", "motor thrust cap per propeller", &Vehicle::T_cap, false, 0, kInf, true, true, false},
    {"V_zero", "m s-1", "inflow speed of zero thrust", &Vehicle::V_zero, false, 0, kInf, true, true, false},
    {"p_T", "1", "thrust fall-off exponent", &Vehicle::p_T, false, 0, kInf, true, true, false},
    {"w_T", "rad s-1", "motor bandwidth", &Vehicle::w_T, false, 0, kInf, true, true, false},
    {"w_de", "rad s-1", "elevon bandwidth", &Vehicle::w_de, false, 0, kInf, true, true, false},
    {"tau", "s", "input delay", &Vehicle::tau, false, 0, kInf, false, true, false},
}};

/// for_each_parameter visits the members in the order of the table.
constexpr bool visit_order_matches_table() {
  Vehicle v;
  bool ok = true;
  for_each_parameter(v, [&](int i, double& x) { ok = ok && &(v.*kTable[i].member) == &x; });
  return ok;
}
static_assert(visit_order_matches_table(), "for_each_parameter and the parameter table disagree");

std::string format_bound(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

std::span<const ParameterInfo> parameter_table() { return kTable; }

const ParameterInfo* find_parameter(std::string_view key) {
  for (const auto& p : kTable)
    if (p.key == key) return &p;
  return nullptr;
}

std::string accepted_range(const ParameterInfo& p) {
  std::ostringstream r;
  r << (p.lower_open ? "(" : "[") << format_bound(p.lower) << ", " << format_bound(p.upper)
    << (p.upper_open ? ")" : "]");
  if (p.nonzero) r << ", nonzero";
  if (!p.unit.empty() && p.unit != "1") r << " " << p.unit;
  return r.str();
}

double get_file_value(const Vehicle& v, const ParameterInfo& p) {
  const double x = v.*p.member;
  return p.degrees ? rad_to_deg(x) : x;
}

void set_file_value(Vehicle& v, const ParameterInfo& p, double value, std::string_view context) {
  const bool ok = std::isfinite(value) &&
                  (p.lower_open ? value > p.lower : value >= p.lower) &&
                  (p.upper_open ? value < p.upper : value <= p.upper) &&
                  !(p.nonzero && value == 0.0);
  if (!ok) {
    std::ostringstream msg;
    msg << context << "." << p.key << " = " << value << ": " << p.meaning
        << " must be in " << accepted_range(p);
    throw std::invalid_argument(msg.str());
  }
  v.*p.member = p.degrees ? deg_to_rad(value) : value;
}

Vehicle vehicle_from_json(const nlohmann::json& j, const Vehicle& base, std::string_view context) {
  if (!j.is_object())
    throw std::invalid_argument(std::string(context) + ": must be a JSON object of parameters");
  Vehicle v = base;
  for (const auto& [key, value] : j.items()) {
    const ParameterInfo* p = find_parameter(key);
    if (!p) {
      std::string known;
      for (const auto& q : kTable) known += (known.empty() ? "" : ", ") + std::string(q.key);
      throw std::invalid_argument(std::string(context) + "." + key +
                                  ": unknown vehicle parameter (accepted: " + known + ")");
    }
    if (!value.is_number())
      throw std::invalid_argument(std::string(context) + "." + key + " = " + value.dump() +
                                  ": must be a number in " + accepted_range(*p));
    set_file_value(v, *p, value.get<double>(), context);
  }
  return v;
}

Vehicle load_vehicle(const std::string& path) {
  const nlohmann::ordered_json j = read_json_file(path, "vehicle file");
  return vehicle_from_json(nlohmann::json::parse(j.dump()), Vehicle{}, path);
}

nlohmann::ordered_json vehicle_to_json(const Vehicle& v) {
  nlohmann::ordered_json out;
  for (const auto& p : kTable) out[std::string(p.key)] = get_file_value(v, p);
  return out;
}

}  // namespace tailsweep::model
