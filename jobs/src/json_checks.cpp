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

std::vector<double> axis_values(const Json& j, const std::string& key) {
  std::vector<double> v;
  if (j.is_array()) {
    if (j.empty()) fail(key, "empty axis: give at least one value");
    for (std::size_t i = 0; i < j.size(); ++i) v.push_back(number(j[i], key + "[" + std::to_string(i) + "]"));
  } else if (j.is_object()) {
    check_keys(j, key, {"start", "stop", "num", "step"});
    if (!j.contains("start")) fail(key + ".start", "missing (an axis object needs start, stop and num or step)");
    if (!j.contains("stop")) fail(key + ".stop", "missing (an axis object needs start, stop and num or step)");
    const double start = number(j["start"], key + ".start");
    const double stop = number(j["stop"], key + ".stop");
    if (j.contains("num") == j.contains("step")) fail(key, "give exactly one of num and step");
    if (j.contains("num")) {
      const long long n = integer(j["num"], key + ".num");
      if (n <= 0) fail(key + ".num", std::to_string(n) + ": must be an integer >= 1");
      if (n > 100'000'000) fail(key + ".num", std::to_string(n) + ": must be <= 100000000");
      if (n == 1 && start != stop) fail(key + ".num", "1 needs start == stop");
      for (long long i = 0; i < n; ++i)
        v.push_back(n == 1 ? start : start + (stop - start) * static_cast<double>(i) / static_cast<double>(n - 1));
    } else {
      const double step = number(j["step"], key + ".step");
      if (!(step > 0)) fail(key + ".step", "must be > 0");
      if (stop < start) fail(key + ".stop", "must be >= start with a step");
      const double n = std::floor((stop - start) / step * (1 + 1e-12)) + 1;
      if (n > 1e8) fail(key + ".step", "gives more than 100000000 values");
      for (long long i = 0; i < static_cast<long long>(n); ++i) v.push_back(start + step * static_cast<double>(i));
    }
  } else {
    fail(key, "must be a list of numbers or an object {start, stop, num|step}");
  }
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) fail(key, "values must be strictly increasing");
  return v;
}

}  // namespace tailsweep::jobs::internal
