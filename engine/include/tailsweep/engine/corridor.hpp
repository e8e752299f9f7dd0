// The static transition corridor as exact curves: for a pitch row, the
// trimmable airspeed intervals, each end solved on the trim equations with
// the limiting constraint active (thrust, elevon or alpha_out bound) or,
// at a fold of the trim curve, located by bisection on the trim of the
// neighbouring root.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "tailsweep/engine/trim.hpp"

namespace tailsweep::engine {

/// Ends are found to this airspeed tolerance, m/s.
inline constexpr double kCorridorTolerance = 1e-6;

/// A trimmable airspeed interval of one pitch row, m/s.
struct AirspeedInterval {
  double lo = 0;
  double hi = 0;
};

/// How an interval end was located.
enum class EndKind : std::uint8_t {
  kBound,       ///< the bound `EndPoint::bound` active (solved exactly on it, or
                ///< bisected to where polishing holds a variable on it)
  kFold,        ///< a fold of the trim curve (no bound active), by bisection
  kUnresolved,  ///< branches kept following one another past kRestarts ends
};

/// An interval end with the trim there: airspeed (m/s), the trim variables
/// (rad, rad, throttle), how it was located and, for kBound, which variable
/// sits at its bound (0 alpha_out, 1 elevon, 2 throttle).
struct EndPoint {
  double airspeed = 0;
  TrimVariables trim;
  EndKind kind = EndKind::kUnresolved;
  int bound = -1;
};

/// The ends of one interval; none where the interval is clipped to the
/// airspeed axis.
struct IntervalEndPoints {
  std::optional<EndPoint> lo, hi;
};

/// Trim curves traced by the probes past interval ends (is there another
/// trim 1e-4 m/s beyond an end?), kept for the ends of the pitch rows that
/// follow: a probe within kProbeReuse m/s of a kept curve's airspeed seeds
/// Newton at its own airspeed from that curve's crossings of its pitch
/// instead of tracing a curve of its own; Newton decides as it does on a
/// fresh trace. For one vehicle and one set of options, used by one thread
/// through one sequence of rows: the results depend on that sequence (a
/// fixed block of consecutive rows), never on threads.
class ProbeCurves {
 public:
  /// m/s: the airspeed gap within which a kept curve seeds a probe.
  static constexpr double kProbeReuse = 0.05;

  ProbeCurves();
  ~ProbeCurves();
  ProbeCurves(const ProbeCurves&) = delete;
  ProbeCurves& operator=(const ProbeCurves&) = delete;

  /// The `fast` decision at (airspeed_mps, pitch_rad) with `probe_options`
  /// (method fast), on a kept curve if one is near enough, else on a curve
  /// traced now and kept.
  TrimPoint decide(const model::Vehicle& v, double airspeed_mps, double pitch_rad, const TrimOptions& probe_options);

 private:
  struct Curves;
  std::unique_ptr<Curves> curves_;
};

/// The airspeed (m/s) where the trims of `pitch_rad` end between
/// `inside` (trims, with the trim `root`) and `outside` (does not), within
/// kCorridorTolerance: the root's branch is followed by bisection to where
/// it stops polishing, the end is solved exactly if a bound is active
/// there, and a trim just beyond (the `fast` decision, whatever
/// `options.method` says) continues on the root found there.
double interval_end(const model::Vehicle& v, const TrimOptions& options, double pitch_rad, double inside,
                    const TrimVariables& root, double outside);

/// interval_end with the trim at the end and how it was located; with
/// `probes`, the probes past the end go through it.
EndPoint interval_end_point(const model::Vehicle& v, const TrimOptions& options, double pitch_rad, double inside,
                            const TrimVariables& root, double outside, ProbeCurves* probes = nullptr);

/// The trimmable intervals of one pitch row from its classification
/// `trimmed` and trims `roots` (read where trimmed) at the ascending
/// airspeeds `airspeed_mps`: each run of trimmed
/// airspeeds, its ends refined by interval_end towards the neighbouring
/// untrimmed airspeeds; a run that reaches the first or last airspeed ends
/// there (the corridor is clipped to the airspeed axis). Runs whose ends
/// meet within kCorridorTolerance (an untrimmed grid point that the
/// branches on both sides reach) are one interval. With `ends`, also each
/// interval's end points, in the same order. With `probes`, the probes
/// past the ends go through it (see ProbeCurves).
std::vector<AirspeedInterval> row_intervals(const model::Vehicle& v, const TrimOptions& options, double pitch_rad,
                                            std::span<const double> airspeed_mps,
                                            std::span<const std::uint8_t> trimmed,
                                            std::span<const TrimVariables> roots,
                                            std::vector<IntervalEndPoints>* ends = nullptr,
                                            ProbeCurves* probes = nullptr);

}  // namespace tailsweep::engine
