// Design sensitivities of a run (sensitivities.hpp).
#include "sensitivities.hpp"

#include <limits>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "tailsweep/engine/sensitivity.hpp"

namespace tailsweep::jobs::internal {

outputs::Sensitivities corridor_sensitivities(const Spec& spec, const std::vector<model::Vehicle>& vehicles,
                                              const CorridorEnds& ends, int threads) {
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
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, ends.size() * n_pitch, [&](std::size_t row) {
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
    });
  });
  return out;
}

}  // namespace tailsweep::jobs::internal
