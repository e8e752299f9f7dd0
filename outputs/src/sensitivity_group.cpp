// The /sensitivities group, written from the table of sensitivity_records.hpp.
#include "sensitivity_group.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "sensitivity_records.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {

void validate_sensitivities(const Sensitivities& s) {
  const std::size_t n = s.parameters.size();
  if (n == 0 || s.units.size() != n)
    throw std::invalid_argument("Sensitivities: give at least one parameter and one unit per parameter");
  for (const auto* d : {&s.d_interval_lo, &s.d_interval_hi})
    if (d->size() % n != 0 || d->size() != s.d_interval_lo.size())
      throw std::invalid_argument("Sensitivities: d_interval_lo and d_interval_hi must hold the same number of "
                                  "rows of " + std::to_string(n) + " parameters");
  const std::size_t cases = s.sensitivity_valid.size();
  for (const auto* d : {&s.d_objective, &s.d_t_final, &s.d_dh_final, &s.d_dh_max_loss})
    if (d->size() != cases * n)
      throw std::invalid_argument("Sensitivities: the per-case derivatives must hold one row of " + std::to_string(n) +
                                  " parameters per entry of sensitivity_valid");
}

void write_sensitivities(hid_t file, const Sensitivities& s) {
  namespace r = sensitivity_records;
  Handle group = create_group(file, "sensitivities");
  Handle parameter = write_string_array(group.id(), r::kParameter.name, s.parameters);
  set_attribute(parameter.id(), "long_name", r::kParameter.metadata.long_name);
  set_dimension_scale(parameter.id(), r::kParameter.name);
  create_text_variable(group.id(), r::kParameterUnits, s.units, parameter.id());
  const std::size_t rows = s.d_interval_lo.size() / s.parameters.size();
  Handle interval = create_coordinate<std::int32_t>(group.id(), r::kInterval, indices(rows));
  for (const auto& [field, values] : {std::pair{&r::kDIntervalLo, &s.d_interval_lo},
                                      std::pair{&r::kDIntervalHi, &s.d_interval_hi}}) {
    Handle d = create_variable<double>(group.id(), *field, {interval.id(), parameter.id()});
    write_dataset<double>(d.id(), *values);
  }
  Handle cases = create_coordinate<std::int32_t>(group.id(), r::kCase, indices(s.sensitivity_valid.size()));
  const std::array<const std::vector<double>*, 4> per_case{&s.d_objective, &s.d_t_final, &s.d_dh_final,
                                                          &s.d_dh_max_loss};
  for (std::size_t k = 0; k < per_case.size(); ++k) {
    Handle d = create_variable<double>(group.id(), r::kCaseDerivatives[k], {cases.id(), parameter.id()});
    write_dataset<double>(d.id(), *per_case[k]);
  }
  Handle valid = create_variable<std::uint8_t>(group.id(), r::kSensitivityValid, {cases.id()});
  write_dataset<std::uint8_t>(valid.id(), s.sensitivity_valid);
}

}  // namespace tailsweep::outputs::internal
