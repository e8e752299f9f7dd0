// Checked reading of spec JSON.
#include "json_checks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tailsweep::jobs::internal {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument("spec: " + key + ": " + what);
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

void check_keys(const Json& j, const std::string& where, const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : j.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string best;
    std::size_t best_d = 3;
    for (const auto& a : allowed) {
      const std::size_t d = edit_distance(key, a);
      if (d < best_d) best_d = d, best = a;
    }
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
