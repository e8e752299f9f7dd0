// The spec's `sensitivities` switch (sensitivity_spec.hpp).
#include "sensitivity_spec.hpp"

#include <algorithm>
#include <string>

#include "tailsweep/jobs/suggest.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::jobs::internal {

namespace {

/// The parameter list of `j` (true, false or symbols), named `where`.
std::vector<std::size_t> parameters(const Json& j, const std::string& where) {
  const auto table = model::parameter_table();
  std::vector<std::size_t> out;
  if (j.is_boolean()) {
    if (j.get<bool>())
      for (std::size_t i = 0; i < table.size(); ++i) out.push_back(i);
    return out;
  }
  if (!j.is_array() || j.empty())
    fail(where, j.dump() + ": must be true, false or a non-empty list of parameter symbols");
  for (std::size_t k = 0; k < j.size(); ++k) {
    const std::string key = where + "[" + std::to_string(k) + "]";
    if (!j[k].is_string()) fail(key, j[k].dump() + ": must be a parameter symbol (docs/model.md section 7)");
    const std::string symbol = j[k].get<std::string>();
    const model::ParameterInfo* p = model::find_parameter(symbol);
    if (!p) {
      std::vector<std::string> symbols;
      for (const auto& q : table) symbols.emplace_back(q.key);
      const std::string best = nearest(symbol, symbols);
      fail(key, "\"" + symbol + "\" is not a vehicle parameter (docs/model.md section 7)" +
                    (best.empty() ? "" : "; did you mean \"" + best + "\"?"));
    }
    const auto index = static_cast<std::size_t>(p - table.data());
    if (std::ranges::find(out, index) != out.end()) fail(key, "\"" + symbol + "\" is listed twice");
    out.push_back(index);
  }
  return out;
}

}  // namespace

SensitivitySwitch parse_sensitivities(const Json& j) {
  if (!j.is_object()) return {parameters(j, "sensitivities"), false};
  check_keys(j, "sensitivities", {"parameters", "grid"});
  if (!j.contains("parameters")) fail("sensitivities.parameters", "missing: true or a list of parameter symbols");
  SensitivitySwitch s{parameters(j["parameters"], "sensitivities.parameters"), false};
  if (j.contains("grid")) {
    if (!j["grid"].is_boolean()) fail("sensitivities.grid", j["grid"].dump() + ": must be true or false");
    s.grid = j["grid"].get<bool>();
  }
  if (s.grid && s.parameters.empty())
    fail("sensitivities.grid", "true needs parameters: give sensitivities.parameters true or a list of symbols");
  return s;
}

}  // namespace tailsweep::jobs::internal
