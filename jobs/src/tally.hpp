// What a run has finished (private to the jobs layer): counts by status,
// the trimmed flags of every design for its envelope, each case's path for
// the static-versus-dynamic comparison, and why static jobs failed.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/jobs/job_list.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::jobs::internal {

/// A case's path in the (airspeed m/s, pitch rad) plane.
struct Path {
  std::vector<double> airspeed, pitch;
};

class Tally {
 public:
  Tally(const Spec& spec, const JobList& jobs);

  /// Records case `c`. Thread-safe for distinct cases.
  void record_case(std::size_t c, const outputs::TransitionCase& out);
  /// Records column `k` (every pitch, in order) and why it failed (empty:
  /// it did not); returns its number of error points. Thread-safe for
  /// distinct columns.
  std::int64_t record_column(std::size_t k, const std::vector<engine::TrimPoint>& column, std::string message);

  std::size_t cases_done() const { return cases_done_.load(); }
  std::size_t columns_done() const { return columns_done_.load(); }
  /// trimmed[p * n_airspeed + a] of design d: 1 where the point trims.
  const std::vector<std::uint8_t>& trimmed(std::size_t design) const { return trimmed_[design]; }
  /// roots[p * n_airspeed + a] of design d: the stored trim where trimmed,
  /// where the corridor's interval ends start from.
  const std::vector<engine::TrimVariables>& roots(std::size_t design) const { return roots_[design]; }
  /// Whether a column of design d has time_limit points (its corridor is unknown).
  bool cut_short(std::size_t design) const;
  /// The path of each case (none without a static grid to compare with).
  const std::vector<Path>& paths() const { return paths_; }
  /// Trim points by status name (not_run left out), empty without a grid.
  std::map<std::string, std::int64_t> point_counts() const;
  /// Transition cases by status name.
  std::map<std::string, std::int64_t> case_counts() const;
  /// Why static jobs failed, in job order.
  std::vector<std::string> failures() const;

 private:
  const JobList& jobs_;
  std::size_t n_pitch_, n_airspeed_;
  const Spec& spec_;
  std::vector<model::Vehicle> vehicles_;            // by design
  std::vector<std::vector<std::uint8_t>> trimmed_;  // by design, written by the job owning (d, a) only
  std::vector<std::vector<engine::TrimVariables>> roots_;  // likewise
  std::vector<std::array<std::int64_t, enum_count<engine::TrimStatus>>> column_counts_;
  std::vector<std::string> column_messages_;
  std::vector<engine::TransitionStatus> case_status_;
  std::vector<Path> paths_;
  std::atomic<std::size_t> cases_done_{0}, columns_done_{0};
};

}  // namespace tailsweep::jobs::internal
