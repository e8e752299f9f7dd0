// The axis design generators (designs.hpp): product, zip, one at a time.
#include "tailsweep/jobs/designs.hpp"

namespace tailsweep::jobs {
namespace {

/// An empty table of `count` designs over the parameters of `axes`.
DesignTable table_for(const std::vector<ParameterAxis>& axes, std::size_t count) {
  DesignTable t;
  t.count = count;
  for (const ParameterAxis& a : axes) {
    t.parameters.push_back(a.parameter);
    t.values.emplace_back(count);
  }
  return t;
}

/// The axis sizes of `axes`.
std::vector<std::size_t> sizes_of(const std::vector<ParameterAxis>& axes) {
  std::vector<std::size_t> sizes;
  for (const ParameterAxis& a : axes) sizes.push_back(a.values.size());
  return sizes;
}

}  // namespace

std::size_t product_size(std::span<const std::size_t> sizes) {
  std::size_t n = 1;
  for (std::size_t s : sizes) n *= s;
  return n;
}

std::size_t product_element(std::span<const std::size_t> sizes, std::size_t k, std::size_t i) {
  std::size_t stride = 1;  // combinations per element of axis k: the product of the later axes
  for (std::size_t j = k + 1; j < sizes.size(); ++j) stride *= sizes[j];
  return (i / stride) % sizes[k];
}

std::size_t ProductDesigns::count() const { return product_size(sizes_of(axes)); }

DesignTable ProductDesigns::generate(const model::Vehicle&) const {
  DesignTable t = table_for(axes, count());
  const std::vector<std::size_t> sizes = sizes_of(axes);
  for (std::size_t k = 0; k < axes.size(); ++k)
    for (std::size_t d = 0; d < t.count; ++d) t.values[k][d] = axes[k].values[product_element(sizes, k, d)];
  return t;
}

std::size_t ZipDesigns::count() const { return axes.empty() ? 1 : axes.front().values.size(); }

DesignTable ZipDesigns::generate(const model::Vehicle&) const {
  DesignTable t = table_for(axes, count());
  for (std::size_t k = 0; k < axes.size(); ++k) t.values[k] = axes[k].values;
  return t;
}

std::size_t OneAtATimeDesigns::count() const {
  std::size_t n = 1;  // the base vehicle
  for (const ParameterAxis& a : axes) n += a.values.size();
  return n;
}

DesignTable OneAtATimeDesigns::generate(const model::Vehicle& base) const {
  DesignTable t = table_for(axes, count());
  std::size_t first = 1;  // design 0 is the base vehicle
  for (std::size_t k = 0; k < axes.size(); ++k) {
    t.values[k].assign(t.count, model::get_file_value(base, *axes[k].parameter));
    for (std::size_t i = 0; i < axes[k].values.size(); ++i) t.values[k][first + i] = axes[k].values[i];
    first += axes[k].values.size();
  }
  return t;
}

}  // namespace tailsweep::jobs
