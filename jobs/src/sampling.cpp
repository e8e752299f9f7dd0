// Random designs over parameter ranges, reproducible from the spec seed: a
// Latin hypercube, or a Sobol sequence (Joe-Kuo direction numbers) with a
// random digital shift (XOR scrambling).
#include <algorithm>
#include <array>
#include <bit>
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

/// Joe-Kuo primitive polynomials (degree s, coefficients a) and initial
/// direction numbers m for dimensions 2..10 (dimension 1 is van der Corput).
struct Direction {
  unsigned s, a;
  std::array<unsigned, 5> m;
};
constexpr std::array<Direction, 9> kJoeKuo{{
    {1, 0, {1}}, {2, 1, {1, 3}}, {3, 1, {1, 3, 1}}, {3, 2, {1, 1, 1}}, {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}}, {5, 2, {1, 1, 5, 5, 17}}, {5, 4, {1, 1, 5, 5, 5}}, {5, 7, {1, 1, 7, 11, 19}},
}};
constexpr std::size_t kMaxSobolDimensions = kJoeKuo.size() + 1;

/// The 32 direction numbers of dimension `dim` (0-based), scaled by 2^32.
std::array<std::uint32_t, 32> direction_numbers(std::size_t dim) {
  std::array<std::uint32_t, 32> v{};
  if (dim == 0) {
    for (unsigned k = 0; k < 32; ++k) v[k] = 1u << (31 - k);
    return v;
  }
  const Direction& d = kJoeKuo[dim - 1];
  for (unsigned k = 0; k < d.s; ++k) v[k] = d.m[k] << (31 - k);
  for (unsigned k = d.s; k < 32; ++k) {
    v[k] = v[k - d.s] ^ (v[k - d.s] >> d.s);
    for (unsigned i = 1; i < d.s; ++i)
      if ((d.a >> (d.s - 1 - i)) & 1u) v[k] ^= v[k - i];
  }
  return v;
}

/// n points of dimension `dim` in [0, 1): Gray-code order, shifted by `shift`.
std::vector<double> sobol(std::size_t dim, std::size_t n, std::uint32_t shift) {
  const std::array<std::uint32_t, 32> v = direction_numbers(dim);
  std::vector<double> out(n);
  std::uint32_t x = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = static_cast<double>(x ^ shift) * 0x1.0p-32;
    const unsigned c = static_cast<unsigned>(std::countr_one(i));  // rightmost zero bit of i
    x ^= v[c];
  }
  return out;
}

}  // namespace

std::vector<ParameterAxis> random_designs(const Json& j, std::uint64_t seed, const model::Vehicle& base) {
  const std::string w = "sampling";
  if (!j.is_object()) fail(w, "must be {\"method\": \"latin_hypercube\", \"samples\": N, \"ranges\": {SYMBOL: [lo, hi]}}");
  check_keys(j, w, {"method", "samples", "ranges"});
  const bool lhs = j.contains("method") && j["method"] == "latin_hypercube";
  if (!lhs && !(j.contains("method") && j["method"] == "sobol"))
    fail(w + ".method", (j.contains("method") ? j["method"].dump() : std::string("missing")) +
                            ": accepted: \"latin_hypercube\", \"sobol\"");
  if (!j.contains("samples")) fail(w + ".samples", "missing: the number of designs");
  const long long n = integer(j["samples"], w + ".samples");
  if (n < 1 || n > 10'000'000) fail(w + ".samples", std::to_string(n) + ": must be in [1, 10000000]");
  if (!j.contains("ranges") || !j["ranges"].is_object() || j["ranges"].empty())
    fail(w + ".ranges", "give at least one parameter range {SYMBOL: [lo, hi]}");
  std::vector<std::string> symbols;
  for (const auto& p : model::parameter_table()) symbols.emplace_back(p.key);
  check_keys(j["ranges"], w + ".ranges", symbols);
  if (!lhs && j["ranges"].size() > kMaxSobolDimensions)
    fail(w + ".ranges", std::to_string(j["ranges"].size()) + " parameters: sobol takes at most " +
                            std::to_string(kMaxSobolDimensions));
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
    if (lhs) {
      // One sample in each of n equal strata, strata in a random order.
      std::vector<std::size_t> strata(static_cast<std::size_t>(n));
      std::iota(strata.begin(), strata.end(), 0);
      for (std::size_t i = strata.size(); i > 1; --i) std::swap(strata[i - 1], strata[splitmix64(state) % i]);
      for (std::size_t i = 0; i < strata.size(); ++i)
        a.values.push_back(lo + (static_cast<double>(strata[i]) + unit(state)) / static_cast<double>(n) * (hi - lo));
    } else {
      const auto shift = static_cast<std::uint32_t>(splitmix64(state) >> 32);
      for (double u : sobol(axes.size(), static_cast<std::size_t>(n), shift)) a.values.push_back(lo + u * (hi - lo));
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

}  // namespace tailsweep::jobs::internal
