// Random designs (designs.hpp), reproducible from the spec seed: a Latin
// hypercube, or a Sobol sequence (Joe-Kuo direction numbers) with a random
// digital shift (XOR scrambling); Saltelli's design for Sobol indices
// built on either.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <numeric>

#include "tailsweep/jobs/designs.hpp"
#include "tailsweep/model/splitmix.hpp"

namespace tailsweep::jobs {
namespace {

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
static_assert(kMaxSobolDimensions == kJoeKuo.size() + 1);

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

DesignTable RandomDesigns::generate(const model::Vehicle&) const {
  model::SplitMix64 rng{seed ^ 0x6c68735f6c617469ull};  // the designs' own stream
  DesignTable t;
  t.count = samples;
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const auto [parameter, lo, hi] = ranges[k];
    std::vector<double> values;
    if (method == SamplingMethod::kLatinHypercube) {
      // One sample in each of n equal strata, strata in a random order.
      std::vector<std::size_t> strata(samples);
      std::iota(strata.begin(), strata.end(), 0);
      for (std::size_t i = strata.size(); i > 1; --i) std::swap(strata[i - 1], strata[rng.next() % i]);
      for (std::size_t i = 0; i < strata.size(); ++i)
        values.push_back(lo + (static_cast<double>(strata[i]) + rng.unit()) / static_cast<double>(samples) * (hi - lo));
    } else {
      const auto shift = static_cast<std::uint32_t>(rng.next() >> 32);
      for (double u : sobol(k, samples, shift)) values.push_back(lo + u * (hi - lo));
    }
    t.parameters.push_back(parameter);
    t.values.push_back(std::move(values));
  }
  return t;
}

}  // namespace tailsweep::jobs

namespace tailsweep::jobs {

DesignTable SaltelliDesigns::generate(const model::Vehicle& vehicle) const {
  const std::size_t k = base.ranges.size(), n = base.samples;
  RandomDesigns both = base;  // one draw over 2k ranges: A's columns, then B's
  both.ranges.insert(both.ranges.end(), base.ranges.begin(), base.ranges.end());
  const DesignTable ab = both.generate(vehicle);
  DesignTable t;
  t.count = count();
  t.saltelli_rows = n;
  for (std::size_t i = 0; i < k; ++i) {
    t.parameters.push_back(base.ranges[i].parameter);
    const std::vector<double>& a = ab.values[i];
    const std::vector<double>& b = ab.values[k + i];
    std::vector<double> column;
    column.reserve(t.count);
    column.insert(column.end(), a.begin(), a.end());  // A
    column.insert(column.end(), b.begin(), b.end());  // B
    for (std::size_t m = 0; m < k; ++m) {              // A_B^(m): column m from B
      const std::vector<double>& from = m == i ? b : a;
      column.insert(column.end(), from.begin(), from.end());
    }
    t.values.push_back(std::move(column));
  }
  return t;
}

}  // namespace tailsweep::jobs
