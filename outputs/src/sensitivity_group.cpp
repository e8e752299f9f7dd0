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
  const std::size_t points = s.grid_designs * s.grid_pitch_deg.size() * s.grid_airspeed_mps.size() * n;
  for (const auto* d : {&s.d_alpha_out, &s.d_elevon, &s.d_thrust})
    if (d->size() != points)
      throw std::invalid_argument("Sensitivities: the grid derivatives must hold one row of " + std::to_string(n) +
                                  " parameters per grid point (or none)");
  const std::size_t cells = s.sobol_outputs.size() * s.sobol_parameters.size();
  if (s.sobol_first.size() != cells || s.sobol_total.size() != cells || s.sobol_first_ci.size() != 2 * cells ||
      s.sobol_total_ci.size() != 2 * cells || s.sobol_rows_used.size() != s.sobol_outputs.size() ||
      s.sobol_failed_designs.size() != s.sobol_outputs.size())
    throw std::invalid_argument("Sensitivities: the Sobol indices must hold one value per (output, parameter), two "
                                "per interval and one count of each kind per output");
}

namespace {

/// A text coordinate of `field` holding `texts`.
Handle text_coordinate(hid_t group, const Field<Text>& field, const std::vector<std::string>& texts) {
  Handle scale = write_string_array(group, field.name, texts);
  set_attribute(scale.id(), "long_name", field.metadata.long_name);
  set_dimension_scale(scale.id(), field.name);
  return scale;
}

/// The Sobol indices, their intervals and counts (zero-length without them).
void write_sobol(hid_t group, const Sensitivities& s) {
  namespace r = sensitivity_records;
  Handle outputs = text_coordinate(group, r::kSobolOutput, s.sobol_outputs);
  Handle parameters = text_coordinate(group, r::kSobolParameter, s.sobol_parameters);
  Handle bound = text_coordinate(group, r::kBound, {"lower", "upper"});
  for (const auto& [field, values] : {std::pair{&r::kSobolIndices[0], &s.sobol_first},
                                      std::pair{&r::kSobolIndices[1], &s.sobol_total}}) {
    Handle d = create_variable<double>(group, *field, {outputs.id(), parameters.id()});
    write_dataset<double>(d.id(), *values);
  }
  for (const auto& [field, values] : {std::pair{&r::kSobolIntervals[0], &s.sobol_first_ci},
                                      std::pair{&r::kSobolIntervals[1], &s.sobol_total_ci}}) {
    Handle d = create_variable<double>(group, *field, {outputs.id(), parameters.id(), bound.id()});
    write_dataset<double>(d.id(), *values);
  }
  for (const auto& [field, values] : {std::pair{&r::kSobolCounts[0], &s.sobol_rows_used},
                                      std::pair{&r::kSobolCounts[1], &s.sobol_failed_designs}}) {
    Handle d = create_variable<std::int64_t>(group, *field, {outputs.id()});
    write_dataset<std::int64_t>(d.id(), *values);
  }
}

}  // namespace

void write_sensitivities(hid_t file, const Sensitivities& s) {
  namespace r = sensitivity_records;
  Handle group = create_group(file, "sensitivities");
  Handle parameter = text_coordinate(group.id(), r::kParameter, s.parameters);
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
  write_sobol(group.id(), s);
  if (s.grid_designs == 0) return;  // no grid derivatives asked
  Handle design = create_coordinate<std::int32_t>(group.id(), r::kDesign, indices(s.grid_designs));
  Handle pitch = create_coordinate<double>(group.id(), r::kPitch, s.grid_pitch_deg);
  Handle airspeed = create_coordinate<double>(group.id(), r::kAirspeed, s.grid_airspeed_mps);
  const std::array<const std::vector<double>*, 3> grid{&s.d_alpha_out, &s.d_elevon, &s.d_thrust};
  for (std::size_t k = 0; k < grid.size(); ++k) {
    Handle d = create_variable<double>(group.id(), r::kGridDerivatives[k],
                                       {design.id(), pitch.id(), airspeed.id(), parameter.id()});
    write_dataset<double>(d.id(), *grid[k]);
  }
}

}  // namespace tailsweep::outputs::internal
