// Design generators in the manner of DOE generators: each a small type
// that turns parameter axes or ranges into the design table, one row of
// vehicle-parameter values per design. Values are in file units
// (model::ParameterInfo::unit); design d is row d of every column.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "tailsweep/model/enum_names.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::jobs {

/// One swept vehicle parameter: its table entry and values in file units.
struct ParameterAxis {
  const model::ParameterInfo* parameter = nullptr;
  std::vector<double> values;
};

/// A parameter range [lo, hi) in file units, for random designs.
struct ParameterRange {
  const model::ParameterInfo* parameter = nullptr;
  double lo = 0, hi = 1;
};

/// The design table: values[k][d] is parameter k of design d, file units.
struct DesignTable {
  std::size_t count = 1;                               ///< designs, >= 1
  std::vector<const model::ParameterInfo*> parameters;  ///< the swept parameters
  std::vector<std::vector<double>> values;              ///< one column per parameter
  /// N, the base rows of a Saltelli design (SaltelliDesigns); 0: another
  /// design. Design b * N + j is row j of matrix b: A (b = 0), B (b = 1),
  /// A_B^(i) (b = 2 + i, A with column i taken from B).
  std::size_t saltelli_rows = 0;
};

/// How the design axes combine into designs (the spec's `combine`).
enum class Combine : std::uint8_t {
  kProduct = 0,     ///< every combination, first axis slowest
  kZip = 1,         ///< axes of equal length vary together
  kOneAtATime = 2,  ///< design 0 the base vehicle, then each value of each axis alone
};

/// How random designs are drawn (the spec's `sampling.method`).
enum class SamplingMethod : std::uint8_t {
  kLatinHypercube = 0,  ///< one sample in each of n equal strata of every range
  kSobol = 1,           ///< scrambled Sobol points (Joe-Kuo directions, digital shift)
};

/// The number of combinations of axes of `sizes` elements.
std::size_t product_size(std::span<const std::size_t> sizes);
/// The element of axis `k` in combination `i` (< product_size) of a product
/// over axes of `sizes` elements, the first axis varying slowest.
std::size_t product_element(std::span<const std::size_t> sizes, std::size_t k, std::size_t i);

/// Every combination of the axes, the first axis varying slowest.
struct ProductDesigns {
  std::vector<ParameterAxis> axes;
  std::size_t count() const;
  DesignTable generate(const model::Vehicle& base) const;
};

/// Axes of equal length varying together: design d takes value d of each.
struct ZipDesigns {
  std::vector<ParameterAxis> axes;
  std::size_t count() const;
  DesignTable generate(const model::Vehicle& base) const;
};

/// Design 0 the base vehicle, then each value of each axis with every
/// other parameter at its base value.
struct OneAtATimeDesigns {
  std::vector<ParameterAxis> axes;
  std::size_t count() const;
  DesignTable generate(const model::Vehicle& base) const;
};

/// `samples` random designs over `ranges`, reproducible from `seed`.
struct RandomDesigns {
  SamplingMethod method = SamplingMethod::kLatinHypercube;
  std::vector<ParameterRange> ranges;
  std::size_t samples = 1;
  std::uint64_t seed = 1;
  std::size_t count() const { return samples; }
  DesignTable generate(const model::Vehicle& base) const;
};

/// Saltelli's sample design for Sobol indices over `base.ranges` (k
/// parameters): matrices A and B of `base.samples` (N) rows each, drawn
/// together as one random design over 2k ranges (A the first k columns, B
/// the last k), then the k matrices A_B^(i); N (k + 2) designs in the order
/// of DesignTable::saltelli_rows.
struct SaltelliDesigns {
  RandomDesigns base;
  std::size_t count() const { return base.samples * (base.ranges.size() + 2); }
  DesignTable generate(const model::Vehicle& vehicle) const;
};

/// Largest number of ranges a Sobol design takes (its direction numbers).
inline constexpr std::size_t kMaxSobolDimensions = 10;

using DesignGenerator = std::variant<ProductDesigns, ZipDesigns, OneAtATimeDesigns, RandomDesigns, SaltelliDesigns>;

}  // namespace tailsweep::jobs

template <>
struct tailsweep::EnumNames<tailsweep::jobs::Combine> {
  static constexpr std::array<std::string_view, 3> names{"product", "zip", "one_at_a_time"};
};
template <>
struct tailsweep::EnumNames<tailsweep::jobs::SamplingMethod> {
  static constexpr std::array<std::string_view, 2> names{"latin_hypercube", "sobol"};
};
