// Checked reading of spec JSON.
#include "json_checks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tailsweep/jobs/suggest.hpp"

namespace tailsweep::jobs::internal {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument("spec: " + key + ": " + what);
}

void check_keys(const Json& j, const std::string& where, const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : j.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const std::string best = nearest(key, allowed);
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail(where.empty() ? key : where + "." + key,
         "unknown key" + (best.empty() ? "" : " (did you mean '" + best + "'?)") + "; accepted: " + list);
  }
}

std::string path(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

double number(const Json& j, const std::string& key) {
  if (!j.is_number()) fail(key, j.dump() + " is not a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

long long integer(const Json& j, const std::string& key) {
  if (!j.is_number_integer()) fail(key, j.dump() + " is not an integer");
  return j.get<long long>();
}

}  // namespace tailsweep::jobs::internal
