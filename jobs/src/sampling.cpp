// Random designs: a Latin hypercube over parameter ranges, reproducible from
// the spec seed.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

#include "json_checks.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace tailsweep::jobs::internal {
namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t x = (state += 0x9E3779B97F4A7C15ull);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double unit(std::uint64_t& state) { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<ParameterAxis> latin_hypercube(const Json& j, std::uint64_t seed, const model::Vehicle& base) {
  const std::string w = "sampling";
  if (!j.is_object()) fail(w, "must be {\"method\": \"latin_hypercube\", \"samples\": N, \"ranges\": {SYMBOL: [lo, hi]}}");
  check_keys(j, w, {"method", "samples", "ranges"});
  if (!j.contains("method") || j["method"] != "latin_hypercube")
    fail(w + ".method", (j.contains("method") ? j["method"].dump() : std::string("missing")) +
                            ": accepted: \"latin_hypercube\"");
  if (!j.contains("samples")) fail(w + ".samples", "missing: the number of designs");
  const long long n = integer(j["samples"], w + ".samples");
  if (n < 1 || n > 10'000'000) fail(w + ".samples", std::to_string(n) + ": must be in [1, 10000000]");
  if (!j.contains("ranges") || !j["ranges"].is_object() || j["ranges"].empty())
    fail(w + ".ranges", "give at least one parameter range {SYMBOL: [lo, hi]}");
  std::vector<std::string> symbols;
  for (const auto& p : model::parameter_table()) symbols.emplace_back(p.key);
  check_keys(j["ranges"], w + ".ranges", symbols);
  std::uint64_t state = seed ^ 0x6c68735f6c617469ull;  // the designs' own stream
  std::vector<ParameterAxis> axes;
  for (const auto& [key, range] : j["ranges"].items()) {
    const std::string k = w + ".ranges." + key;
    if (!range.is_array() || range.size() != 2) fail(k, "must be [lo, hi]");
    const double lo = number(range[0], k + "[0]"), hi = number(range[1], k + "[1]");
    if (!(lo < hi)) fail(k, "needs lo < hi");
    ParameterAxis a{model::find_parameter(key), {}};
    model::Vehicle probe = base;
    model::set_file_value(probe, *a.parameter, lo, "spec: " + w + ".ranges");
    model::set_file_value(probe, *a.parameter, hi, "spec: " + w + ".ranges");
    // One sample in each of n equal strata, strata in a random order.
    std::vector<std::size_t> strata(static_cast<std::size_t>(n));
    std::iota(strata.begin(), strata.end(), 0);
    for (std::size_t i = strata.size(); i > 1; --i) std::swap(strata[i - 1], strata[splitmix64(state) % i]);
    for (std::size_t i = 0; i < strata.size(); ++i)
      a.values.push_back(lo + (static_cast<double>(strata[i]) + unit(state)) / static_cast<double>(n) * (hi - lo));
    axes.push_back(std::move(a));
  }
  return axes;
}

}  // namespace tailsweep::jobs::internal
