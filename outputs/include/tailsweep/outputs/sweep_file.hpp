// Writer of one sweep's HDF5 file in the netCDF-4 shaped layout of
// docs/hdf5-layout.md: groups /, /provenance, /designs, /static and, for
// sweeps with transition cases, /transitions, /trajectories, /messages.
// One writer thread owns the file; workers hand it finished results through
// a bounded queue. Trim and transition angles arrive in rad and are written
// in degrees; envelopes arrive in the grid's file units (pitch in degrees,
// m/s).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tailsweep/engine/comparison.hpp"
#include "tailsweep/engine/envelope.hpp"
#include "tailsweep/engine/sensitivity.hpp"
#include "tailsweep/engine/transition.hpp"
#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/actuators.hpp"
#include "tailsweep/model/dynamics.hpp"

namespace tailsweep::outputs {

/// Vehicle parameters that the sweep varies: one column per parameter.
struct DesignTable {
  std::size_t count = 1;                       ///< number of designs (>= 1)
  std::vector<std::string> names;              ///< model.md symbols, e.g. "m", "T_cap"
  std::vector<std::string> units;              ///< UDUNITS units, e.g. "kg", "N", "degree"
  std::vector<std::vector<double>> values;     ///< values[k][design], file units
};

/// Coordinates of the static grid, in file units; both empty: the sweep has
/// no static grid and the file no /static group.
struct StaticAxes {
  std::vector<double> pitch_deg;      ///< strictly monotonic
  std::vector<double> airspeed_mps;   ///< strictly monotonic
  /// false: a boundary-only run (/static :static_output "boundary"): the
  /// envelope variables without the [design, pitch, airspeed] grid, whose
  /// columns the writer then takes and drops.
  bool grid = true;
};

/// Transition cases of the sweep (groups /transitions, /trajectories,
/// /messages); none: the file has none of these groups.
struct TransitionAxes {
  std::size_t cases = 0;  ///< number of transition cases, < 2^31
};

/// One finished transition case, as a worker hands it to the writer.
/// Angles in rad, speeds m/s, positions m (z down), thrust N, times s.
struct TransitionCase {
  std::size_t design = 0;                     ///< index into /designs
  engine::Objective objective = engine::Objective::kForwardJ1;
  model::ActuatorMode actuator = model::ActuatorMode::kLag;
  model::State<double> initial{};             ///< X(0) = [u, w, q, x, z, theta], SI, rad
  /// The objective's target: final airspeed (m/s) for forward_J1, forward_J2
  /// and forward_flight, climb speed w_f (m/s, < 0 climbs) for hover_climb,
  /// altitude gain (m) for forward_J3; not used by the backward objectives.
  double target_value = 0;
  engine::TransitionResult result;            ///< commands, trajectory and summary
  /// Its design sensitivities, computed with the result where the spec asks
  /// (empty rows otherwise), per file unit of the spec's parameters.
  engine::TransitionSensitivity sensitivity;
};

/// Design sensitivities of the sweep (/sensitivities): derivatives per file
/// unit of each parameter, rows of parameters.size() values.
struct Sensitivities {
  std::vector<std::string> parameters;  ///< symbols of docs/model.md section 7, the last dimension
  std::vector<std::string> units;       ///< their file units (UDUNITS)
  /// d interval_lo / d p and d interval_hi / d p (m/s per parameter unit),
  /// [interval][parameter] row-major, over the intervals of /static in their
  /// order; NaN where an end is clipped to the airspeed axis.
  std::vector<double> d_interval_lo, d_interval_hi;
  /// Per transition case ([case][parameter] row-major, as many cases as
  /// /transitions or none): derivatives of the optimal objective (its units
  /// per parameter unit), t_f (s), h(t_f) - h(0) and the largest altitude
  /// loss (m); NaN where a case has none (not converged).
  std::vector<double> d_objective, d_t_final, d_dh_final, d_dh_max_loss;
  std::vector<std::uint8_t> sensitivity_valid;  ///< per case: 1 where the active set is stable
  /// Grid derivatives (a spec with sensitivities.grid; empty otherwise) over
  /// `grid_designs` designs and the static axes (degree, m/s): d alpha_out
  /// (degree), d elevon (degree), d thrust (N) per parameter unit,
  /// [design][pitch][airspeed][parameter] row-major; NaN where the point did
  /// not trim or dR/dy is singular.
  std::size_t grid_designs = 0;
  std::vector<double> grid_pitch_deg, grid_airspeed_mps;
  std::vector<double> d_alpha_out, d_elevon, d_thrust;
  /// Sobol indices over a Saltelli design (none for other designs): the
  /// outputs' names, the sampled parameters' symbols; indices
  /// [output][parameter] row-major, intervals [output][parameter][lower,
  /// upper]; per output the base rows used and the designs left out.
  std::vector<std::string> sobol_outputs, sobol_parameters;
  std::vector<double> sobol_first, sobol_total, sobol_first_ci, sobol_total_ci;
  std::vector<std::int64_t> sobol_rows_used, sobol_failed_designs;
};

/// Provenance and root attributes written when the file is finished.
struct RunInfo {
  std::string title;          ///< root :title
  std::string source;         ///< "tailsweep X.Y.Z (git SHA)"
  std::string spec_json;      ///< the full spec as run
  std::string vehicle_json;   ///< the base vehicle, keys of model.md section 7
  std::string build;          ///< compiler and flags
  std::string host;
  std::string started;        ///< ISO 8601 UTC
  std::string finished;       ///< ISO 8601 UTC
  std::uint64_t seed = 0;
  int threads = 1;
  int ranks = 1;
  double wall_s = 0;
  std::map<std::string, std::int64_t> job_counts;  ///< by status name
  bool complete = true;       ///< root :run_status "complete" | "partial"
  std::vector<std::string> failures;  ///< why static jobs failed, in job order (/provenance/failure_message)
  std::string spec_hash;      ///< root :spec_hash, identity of the spec (32 hex digits)
  std::uint32_t result_version = 0;  ///< root :result_version, the engine's (engine/result_version.hpp)
  std::string shard;          ///< root :shard "K/N" of a shard's file (1-based); empty: the whole spec
  std::int64_t jobs_reused = 0;      ///< jobs copied from earlier files, not computed (/provenance/jobs_reused)
  /// The finished jobs exactly as computed, in the journal's encoding
  /// (/provenance/job_records): what run --reuse and merge read back.
  std::vector<unsigned char> job_records;
};

/// The identity of every job of the file (tailsweep/jobs/job_identity.hpp),
/// 32 hex digits each; "" where unknown.
struct JobIds {
  std::vector<std::string> columns;  ///< static jobs, [design * airspeeds + airspeed]
  std::vector<std::string> cases;    ///< transition jobs, by case
};

/// Writes one sweep file. Not copyable; the destructor of an unfinished
/// writer stops the thread and leaves the file closed but marked partial.
class SweepWriter {
 public:
  /// Creates `path` (truncating it: the caller decides about overwriting)
  /// and starts the writer thread. `queue_capacity` bounds the columns in
  /// flight. Throws outputs::Error on HDF5 failures.
  SweepWriter(const std::string& path, const DesignTable& designs, const StaticAxes& axes,
              std::size_t queue_capacity = 64);
  /// As above, and lays out /transitions and /trajectories for
  /// `transitions.cases` cases (none when 0). `queue_capacity` bounds the
  /// static blocks and trajectories in flight together.
  SweepWriter(const std::string& path, const DesignTable& designs, const StaticAxes& axes,
              const TransitionAxes& transitions, std::size_t queue_capacity = 64);
  ~SweepWriter();
  SweepWriter(const SweepWriter&) = delete;
  SweepWriter& operator=(const SweepWriter&) = delete;

  /// Thread-safe; blocks while the queue is full. `column[p]` is the point
  /// at pitch index p and airspeed index `airspeed_index` of `design`.
  void submit_static_column(std::size_t design, std::size_t airspeed_index,
                            std::vector<engine::TrimPoint> column);

  /// Records the envelope of a design (written at finish()), extracted on
  /// the file-unit grid (pitch in degrees, airspeed in m/s). Thread-safe.
  void submit_envelope(std::size_t design, engine::Envelope envelope);

  /// Thread-safe; blocks while the queue is full. Records case `case_index`
  /// (< TransitionAxes::cases, each at most once, in any order): its row of
  /// /transitions is written at finish(), its trajectory is appended to
  /// /trajectories once every earlier case has arrived (or at finish(), after
  /// the cases that never arrived, which keep row_size 0). Throws
  /// std::invalid_argument for a bad index, a repeated case or a trajectory
  /// whose arrays differ in length; outputs::Error for an earlier failure of
  /// the writer thread.
  void submit_transition(std::size_t case_index, const TransitionCase& c);

  /// Thread-safe. Records how case `case_index` runs relative to its
  /// design's static envelope; written to /comparison at finish() (the group
  /// exists when any case has one). Throws std::invalid_argument for a bad
  /// index.
  void submit_comparison(std::size_t case_index, const engine::Comparison& c);

  /// Records the design sensitivities (written to /sensitivities at
  /// finish()). Throws std::invalid_argument for inconsistent sizes.
  void submit_sensitivities(Sensitivities s);
  /// Sets the identities written at finish() (/static/job_id,
  /// /transitions/job_id; "" until set). Throws std::invalid_argument
  /// unless there is one per column and one per case.
  void set_job_ids(JobIds ids);

  /// Drains the queue, writes envelopes, transition cases, provenance and
  /// root attributes, closes the file. Rethrows the first error of the writer thread.
  void finish(const RunInfo& info);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tailsweep::outputs
