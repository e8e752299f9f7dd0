// Design sensitivities of a run (sensitivities.hpp).
#include "sensitivities.hpp"

#include <limits>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "tailsweep/engine/sensitivity.hpp"
#include "tsan_edges.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::jobs::internal {

engine::TransitionSensitivity case_sensitivity(const Spec& spec, const model::Vehicle& vehicle,
                                               std::size_t transition, const engine::TransitionResult& result) {
  try {
    return engine::transition_sensitivity(vehicle, spec.transitions[transition].options, result,
                                          spec.sensitivity_parameters);
  } catch (const std::exception&) {  // a perturbed vehicle without its target trim
    return engine::transition_sensitivity(vehicle, spec.transitions[transition].options, engine::TransitionResult{},
                                          spec.sensitivity_parameters);
  }
}

outputs::Sensitivities sweep_sensitivities(const Spec& spec, const std::vector<model::Vehicle>& vehicles,
                                           const CorridorEnds& ends,
                                           const std::vector<engine::TransitionSensitivity>& cases, int threads) {
  const auto table = model::parameter_table();
  outputs::Sensitivities out;
  for (const std::size_t j : spec.sensitivity_parameters) {
    out.parameters.emplace_back(table[j].key);
    out.units.emplace_back(table[j].unit);
  }
  // The first interval of each (design, pitch) row in the file's order.
  const std::size_t n_pitch = spec.pitch_rad.size();
  std::vector<std::size_t> first(ends.size() * n_pitch + 1, 0);
  for (std::size_t d = 0; d < ends.size(); ++d)
    for (std::size_t p = 0; p < n_pitch; ++p)
      first[d * n_pitch + p + 1] = first[d * n_pitch + p] + ends[d][p].size();
  const std::size_t n = out.parameters.size();
  out.d_interval_lo.assign(first.back() * n, std::numeric_limits<double>::quiet_NaN());
  out.d_interval_hi = out.d_interval_lo;
  tbb::task_arena arena(threads);
  TaskEdges edges;
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, ends.size() * n_pitch, edges.body([&](std::size_t row) {
      const std::size_t d = row / n_pitch, p = row % n_pitch;
      for (std::size_t i = 0; i < ends[d][p].size(); ++i) {
        const std::size_t at = (first[row] + i) * n;
        for (const auto& [end, to] : {std::pair{&ends[d][p][i].lo, &out.d_interval_lo},
                                      std::pair{&ends[d][p][i].hi, &out.d_interval_hi}}) {
          if (!*end) continue;  // clipped to the airspeed axis: NaN
          const auto all = engine::end_sensitivity(vehicles[d], spec.pitch_rad[p], **end);
          for (std::size_t k = 0; k < n; ++k) (*to)[at + k] = all[spec.sensitivity_parameters[k]];
        }
      }
    }));
  });
  edges.joined();
  for (const engine::TransitionSensitivity& c : cases) {
    const auto append = [&](std::vector<double>& to, const std::vector<double>& from) {
      to.insert(to.end(), from.begin(), from.end());
    };
    append(out.d_objective, c.d_objective);
    append(out.d_t_final, c.d_t_final);
    append(out.d_dh_final, c.d_dh_final);
    append(out.d_dh_max_loss, c.d_dh_max_loss);
    out.sensitivity_valid.push_back(c.valid ? 1 : 0);
  }
  return out;
}

void add_grid_sensitivities(const Spec& spec, const std::vector<model::Vehicle>& vehicles,
                            const std::vector<const std::vector<std::uint8_t>*>& trimmed,
                            const std::vector<const std::vector<engine::TrimVariables>*>& roots, int threads,
                            outputs::Sensitivities& out) {
  const std::size_t n_design = vehicles.size(), n_pitch = spec.pitch_rad.size(), n_air = spec.airspeed_mps.size();
  const std::size_t n = spec.sensitivity_parameters.size();
  out.grid_designs = n_design;
  out.grid_pitch_deg.clear();
  for (double p : spec.pitch_rad) out.grid_pitch_deg.push_back(model::rad_to_deg(p));
  out.grid_airspeed_mps = spec.airspeed_mps;
  const std::size_t size = n_design * n_pitch * n_air * n;
  for (auto* d : {&out.d_alpha_out, &out.d_elevon, &out.d_thrust})
    d->assign(size, std::numeric_limits<double>::quiet_NaN());
  tbb::task_arena arena(threads);
  TaskEdges edges;
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, n_design * n_pitch, edges.body([&](std::size_t row) {
      const std::size_t d = row / n_pitch, p = row % n_pitch;
      for (std::size_t a = 0; a < n_air; ++a) {
        const std::size_t point = p * n_air + a;
        if (!(*trimmed[d])[point]) continue;
        const auto all = engine::trim_sensitivity(vehicles[d], spec.airspeed_mps[a], spec.pitch_rad[p],
                                                  (*roots[d])[point]);
        const std::size_t at = (row * n_air + a) * n;
        for (std::size_t k = 0; k < n; ++k) {
          const std::size_t j = spec.sensitivity_parameters[k];
          out.d_alpha_out[at + k] = model::rad_to_deg(all[0][j]);
          out.d_elevon[at + k] = model::rad_to_deg(all[1][j]);
          out.d_thrust[at + k] = all[2][j];
        }
      }
    }));
  });
  edges.joined();
}

}  // namespace tailsweep::jobs::internal
