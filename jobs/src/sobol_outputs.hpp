// The Sobol indices of a run over a Saltelli design (private to the jobs
// layer): which results they apportion, and the indices written to
// /sensitivities.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "tailsweep/engine/corridor.hpp"
#include "tailsweep/jobs/spec.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::jobs::internal {

/// The pitch rows (degree) whose corridor widths a Saltelli run apportions.
inline constexpr std::array<double, 2> kSobolPitchDeg{-45.0, -90.0};

/// The row of spec.pitch_rad at `pitch_deg` (within 1e-9 degree), or
/// pitch_rad.size() where the axis lacks it.
std::size_t pitch_row(const Spec& spec, double pitch_deg);

/// The index in spec.transitions of the first forward_J1 transition, or
/// transitions.size() where there is none.
std::size_t forward_j1(const Spec& spec);

/// A converged case's t_f (s) and largest altitude loss (m); NaN otherwise.
struct CaseOutputs {
  double t_final = std::numeric_limits<double>::quiet_NaN();
  double dh_max_loss = std::numeric_limits<double>::quiet_NaN();
};

/// The results of every design of a Saltelli run: the corridor width
/// v_max - v_min (m/s, exact interval ends) at each pitch of kSobolPitchDeg
/// where the spec has a static grid (NaN: no corridor at that pitch or the
/// design's grid cut short, flagged by `cut_short`), and forward J1's t_f
/// and largest altitude loss where it has that transition (NaN: not
/// converged); names and [output][design] values.
struct SobolOutputs {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
};
SobolOutputs sobol_outputs(const Spec& spec, const std::vector<std::vector<std::vector<engine::AirspeedInterval>>>& rows,
                           const std::vector<char>& cut_short, const std::vector<CaseOutputs>& cases);

/// Adds the indices of `y` (Jansen, 95 % bootstrap intervals of 1000
/// resamplings seeded from the spec seed, one stream per output) to `out`.
void add_sobol_indices(const Spec& spec, const SobolOutputs& y, outputs::Sensitivities& out);

}  // namespace tailsweep::jobs::internal
