// Static versus dynamic: where a transition's pitch-airspeed path runs
// relative to the static trim envelope of the same design (the paper's
// section 3.8, Fig. 25).
#pragma once

#include <span>
#include <vector>

#include "tailsweep/engine/corridor.hpp"
#include "tailsweep/engine/trim.hpp"

namespace tailsweep::engine {

/// Comparison of one trajectory with one design's static envelope.
struct Comparison {
  bool start_inside = false;    ///< the first sample is a static trim
  bool end_inside = false;      ///< the last sample is a static trim
  double outside_fraction = 0;  ///< share of samples outside the envelope, 0..1
  double end_distance = 0;      ///< airspeed distance (m/s) from the last sample to the envelope
                                ///< at its pitch: 0 inside, NaN if that pitch never trims
  double max_distance = 0;      ///< the largest such distance over the samples, m/s (NaN as above)
};

/// Compares the samples `airspeed` (m/s), `pitch` (rad) of a trajectory
/// with the envelope given by the exact trimmable intervals `rows[p]` of
/// the ascending pitch rows `pitch_rad`. The first and the last sample are
/// tested by trimming them directly (`fast` decision, so the hover trim at
/// V = 0 counts like any other); a sample is also inside where its
/// airspeed lies within `tolerance_mps` of an interval of the row nearest
/// its pitch, which is how the samples between are tested. A sample beyond
/// the pitch rows by more than half a row spacing is outside, with a NaN
/// distance. The distance of a sample is that of its airspeed to the
/// nearest interval of its row, 0 when inside.
Comparison compare_with_envelope(const model::Vehicle& v, const TrimOptions& options,
                                 std::span<const double> airspeed, std::span<const double> pitch,
                                 std::span<const double> pitch_rad,
                                 const std::vector<std::vector<AirspeedInterval>>& rows,
                                 double tolerance_mps = 0.0);

}  // namespace tailsweep::engine
