// Design sensitivities of a run (sensitivities.hpp).
#include "sensitivities.hpp"

#include <limits>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "tailsweep/engine/sensitivity.hpp"
#include "tsan_edges.hpp"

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

}  // namespace tailsweep::jobs::internal
