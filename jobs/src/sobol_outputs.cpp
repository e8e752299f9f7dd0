// The results a Saltelli run's Sobol indices apportion (sobol_outputs.hpp).
#include "sobol_outputs.hpp"

#include <cmath>

#include "tailsweep/jobs/sobol_indices.hpp"
#include "tailsweep/model/splitmix.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::jobs::internal {

std::size_t pitch_row(const Spec& spec, double pitch_deg) {
  for (std::size_t p = 0; p < spec.pitch_rad.size(); ++p)
    if (std::abs(model::rad_to_deg(spec.pitch_rad[p]) - pitch_deg) <= 1e-9) return p;
  return spec.pitch_rad.size();
}

std::size_t forward_j1(const Spec& spec) {
  for (std::size_t k = 0; k < spec.transitions.size(); ++k)
    if (spec.transitions[k].options.objective == engine::Objective::kForwardJ1) return k;
  return spec.transitions.size();
}

SobolOutputs sobol_outputs(const Spec& spec, const std::vector<std::vector<std::vector<engine::AirspeedInterval>>>& rows,
                           const std::vector<char>& cut_short, const std::vector<CaseOutputs>& cases) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = spec.design_count();
  SobolOutputs y;
  if (spec.has_static())
    for (const double pitch : kSobolPitchDeg) {
      const std::size_t p = pitch_row(spec, pitch);
      std::vector<double> width(n, kNaN);
      for (std::size_t d = 0; d < n; ++d)
        if (!cut_short[d] && !rows[d][p].empty()) width[d] = rows[d][p].back().hi - rows[d][p].front().lo;
      y.names.push_back("corridor_width_" + std::string(pitch < 0 ? "m" : "") +
                        std::to_string(static_cast<int>(std::abs(pitch))));
      y.values.push_back(std::move(width));
    }
  if (const std::size_t k = forward_j1(spec); k < spec.transitions.size()) {
    std::vector<double> t_final(n), loss(n);
    for (std::size_t d = 0; d < n; ++d) {
      const CaseOutputs& c = cases[d * spec.transitions.size() + k];
      t_final[d] = c.t_final;
      loss[d] = c.dh_max_loss;
    }
    y.names.emplace_back("forward_J1_t_final");
    y.values.push_back(std::move(t_final));
    y.names.emplace_back("forward_J1_dh_max_loss");
    y.values.push_back(std::move(loss));
  }
  return y;
}

void add_sobol_indices(const Spec& spec, const SobolOutputs& y, outputs::Sensitivities& out) {
  const std::size_t n = spec.designs.saltelli_rows, k = spec.designs.parameters.size();
  for (const model::ParameterInfo* p : spec.designs.parameters) out.sobol_parameters.emplace_back(p->key);
  out.sobol_outputs = y.names;
  for (std::size_t o = 0; o < y.names.size(); ++o) {
    // One bootstrap stream per output, from the spec seed.
    const SobolEstimate e =
        sobol_indices(y.values[o], n, k, {.seed = model::splitmix64(spec.seed ^ (0x736f626f6cull + o))});
    const auto append = [](std::vector<double>& to, const std::vector<double>& from) {
      to.insert(to.end(), from.begin(), from.end());
    };
    append(out.sobol_first, e.first);
    append(out.sobol_total, e.total);
    append(out.sobol_first_ci, e.first_ci);
    append(out.sobol_total_ci, e.total_ci);
    out.sobol_rows_used.push_back(static_cast<std::int64_t>(e.rows_used));
    out.sobol_failed_designs.push_back(static_cast<std::int64_t>(e.failed_designs));
  }
}

}  // namespace tailsweep::jobs::internal
