// Design sensitivities of a run (private to the jobs layer): the corridor's
// interval ends differentiated with respect to the spec's parameters.
#pragma once

#include <vector>

#include "tailsweep/engine/corridor.hpp"
#include "tailsweep/jobs/spec.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::jobs::internal {

/// The end points of every interval, [design][pitch][interval].
using CorridorEnds = std::vector<std::vector<std::vector<engine::IntervalEndPoints>>>;

/// d interval_lo / d p and d interval_hi / d p of every interval (in the
/// order of /static: design, pitch row, increasing airspeed) for the
/// parameters spec.sensitivity_parameters, per file unit; ends computed on
/// `threads` workers. `vehicles[d]` is design d's vehicle.
outputs::Sensitivities corridor_sensitivities(const Spec& spec, const std::vector<model::Vehicle>& vehicles,
                                              const CorridorEnds& ends, int threads);

}  // namespace tailsweep::jobs::internal
