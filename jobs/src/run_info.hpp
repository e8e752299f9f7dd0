// Provenance of a run, built in one place (private to the jobs layer).
#pragma once

#include <string>

#include "tailsweep/jobs/spec.hpp"
#include "tailsweep/outputs/sweep_file.hpp"
#include "tally.hpp"

namespace tailsweep::jobs::internal {

/// Now as ISO 8601 UTC, to the second.
std::string iso_utc_now();

/// The spec's design table as the writer takes it (symbols and units).
outputs::DesignTable output_designs(const Spec& spec);

/// The provenance and root attributes of a run of `spec` that started at
/// `started` (ISO 8601 UTC), took `wall_s` s on `threads` threads and
/// finished its jobs (`complete`) or not, from what `tally` recorded.
outputs::RunInfo run_info(const Spec& spec, const Tally& tally, const std::string& started, double wall_s,
                          int threads, bool complete);

}  // namespace tailsweep::jobs::internal
