// The /comparison group, written from the table of comparison_records.hpp:
// where each trajectory runs relative to the static envelope of its design.
#include "comparison_group.hpp"

#include "comparison_records.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {

void write_comparison(hid_t file, const std::vector<std::optional<engine::Comparison>>& rows) {
  namespace r = comparison_records;
  Handle group = create_group(file, "comparison");
  Handle cases = create_coordinate<std::int32_t>(group.id(), r::kCase, indices(rows.size()));
  for (const auto& variable : r::kInside) write_row_variable(group.id(), cases.id(), variable, rows);
  for (const auto& variable : r::kMeasures) write_row_variable(group.id(), cases.id(), variable, rows);
}

}  // namespace tailsweep::outputs::internal
