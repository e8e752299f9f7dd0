// Design sensitivities of a run (private to the jobs layer): the corridor's
// interval ends and the transition cases differentiated with respect to
// the spec's parameters.
#pragma once

#include <vector>

#include "tailsweep/engine/corridor.hpp"
#include "tailsweep/engine/sensitivity.hpp"
#include "tailsweep/jobs/spec.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::jobs::internal {

/// The end points of every interval, [design][pitch][interval].
using CorridorEnds = std::vector<std::vector<std::vector<engine::IntervalEndPoints>>>;

/// The sensitivities of one case (transition `transition` of the spec, on
/// `vehicle`) from its stored result; none (NaN, invalid) where the case did
/// not converge or a perturbed vehicle has no target trim.
engine::TransitionSensitivity case_sensitivity(const Spec& spec, const model::Vehicle& vehicle,
                                               std::size_t transition, const engine::TransitionResult& result);

/// /sensitivities for the parameters spec.sensitivity_parameters, per file
/// unit: d interval_lo / d p and d interval_hi / d p of every interval (in
/// the order of /static: design, pitch row, increasing airspeed; none
/// without `ends`), ends computed on `threads` workers, `vehicles[d]` design
/// d's vehicle; and the cases' derivatives (`cases`, one per case).
outputs::Sensitivities sweep_sensitivities(const Spec& spec, const std::vector<model::Vehicle>& vehicles,
                                           const CorridorEnds& ends,
                                           const std::vector<engine::TransitionSensitivity>& cases, int threads);

/// Adds to `out` the grid derivatives (Sensitivities::d_alpha_out, d_elevon,
/// d_thrust) of every design's trimmed points: trimmed[d][p * n_airspeed +
/// a] flags a trim, roots[d][...] is its stored root; by the implicit
/// function theorem on the trim equations there (engine::trim_sensitivity),
/// on `threads` workers.
void add_grid_sensitivities(const Spec& spec, const std::vector<model::Vehicle>& vehicles,
                            const std::vector<const std::vector<std::uint8_t>*>& trimmed,
                            const std::vector<const std::vector<engine::TrimVariables>*>& roots, int threads,
                            outputs::Sensitivities& out);

}  // namespace tailsweep::jobs::internal
