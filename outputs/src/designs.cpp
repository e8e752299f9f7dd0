// The /designs group (designs.hpp): validation of the DesignTable and its
// [design] variables.
#include "designs.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "design_records.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {
namespace {

/// "1" for the spellings of a dimensionless unit ("" and "-").
std::string_view udunits(std::string_view units) {
  return units.empty() || units == "-" ? std::string_view("1") : units;
}

}  // namespace

void validate_designs(const DesignTable& designs) {
  if (designs.count < 1 ||
      designs.count > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("DesignTable.count = " + std::to_string(designs.count) +
                                ": must be in 1..2^31-1");
  }
  if (designs.units.size() != designs.names.size() || designs.values.size() != designs.names.size()) {
    throw std::invalid_argument("DesignTable: names, units and values must have one entry per parameter");
  }
  for (std::size_t k = 0; k < designs.names.size(); ++k) {
    const std::string& name = designs.names[k];
    if (!is_valid_name(name) || name == "design" || name == "design_id") {
      throw std::invalid_argument("DesignTable.names[" + std::to_string(k) + "] = \"" + name +
                                  "\": must be non-empty, without '/', not design or design_id");
    }
    if (std::count(designs.names.begin(), designs.names.end(), name) != 1) {
      throw std::invalid_argument("DesignTable.names: \"" + name + "\" appears twice");
    }
    if (designs.values[k].size() != designs.count) {
      throw std::invalid_argument("DesignTable.values[" + std::to_string(k) + "] (" + name +
                                  ") has " + std::to_string(designs.values[k].size()) +
                                  " values: must have count = " + std::to_string(designs.count));
    }
  }
}

void write_designs(hid_t file, const DesignTable& designs) {
  namespace r = design_records;
  Handle group = create_group(file, "designs");
  const std::vector<std::int32_t> ids = indices(designs.count);
  Handle design = create_coordinate<std::int32_t>(group.id(), r::kDesign, ids);
  Handle design_id = create_variable<std::int32_t>(group.id(), r::kDesignId, {design.id()});
  write_dataset<std::int32_t>(design_id.id(), ids);
  for (std::size_t k = 0; k < designs.names.size(); ++k) {
    const std::string long_name = "vehicle parameter " + designs.names[k] + " (docs/model.md section 7)";
    Field<double> parameter = r::kParameter;
    parameter.name = designs.names[k].c_str();
    parameter.metadata = {udunits(designs.units[k]), long_name};
    Handle variable = create_variable<double>(group.id(), parameter, {design.id()});
    write_dataset<double>(variable.id(), designs.values[k]);
  }
}

}  // namespace tailsweep::outputs::internal
