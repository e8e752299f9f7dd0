// The spec's `sensitivities` switch (sensitivity_spec.hpp).
#include "sensitivity_spec.hpp"

#include <algorithm>
#include <string>

#include "tailsweep/jobs/suggest.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::jobs::internal {

std::vector<std::size_t> parse_sensitivities(const Json& j) {
  const auto table = model::parameter_table();
  std::vector<std::size_t> out;
  if (j.is_boolean()) {
    if (j.get<bool>())
      for (std::size_t i = 0; i < table.size(); ++i) out.push_back(i);
    return out;
  }
  if (!j.is_array() || j.empty())
    fail("sensitivities", j.dump() + ": must be true, false or a non-empty list of parameter symbols");
  for (std::size_t k = 0; k < j.size(); ++k) {
    const std::string key = "sensitivities[" + std::to_string(k) + "]";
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

}  // namespace tailsweep::jobs::internal
