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

}  // namespace

std::size_t ProductDesigns::count() const {
  std::size_t n = 1;
  for (const ParameterAxis& a : axes) n *= a.values.size();
  return n;
}

DesignTable ProductDesigns::generate(const model::Vehicle&) const {
  DesignTable t = table_for(axes, count());
  std::size_t stride = t.count;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::vector<double>& values = axes[k].values;
    stride /= values.size();  // designs per value of axis k: the product of the later axes
    for (std::size_t d = 0; d < t.count; ++d) t.values[k][d] = values[(d / stride) % values.size()];
  }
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
