// Runs a checked spec: transition jobs (one per design and case) and
// static-trim jobs (one per design and airspeed, each trimming every pitch)
// on one TBB task arena, results handed to the one writer thread, envelopes
// extracted per design, provenance recorded.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <ostream>
#include <string>

#include "tailsweep/jobs/spec.hpp"

namespace tailsweep::jobs {

struct RunOptions {
  int threads = 0;             ///< worker threads; 0 = all cores
  bool overwrite = false;      ///< replace an existing output file
  bool progress = true;        ///< progress line on `progress_stream`
  std::ostream* progress_stream = nullptr;  ///< nullptr: std::cerr
  /// When set (e.g. from a SIGINT handler), no further job starts; the jobs
  /// in flight finish and the file is closed as a partial run.
  const std::atomic<bool>* stop = nullptr;
};

struct RunSummary {
  std::map<std::string, std::int64_t> point_counts;  ///< trim points by status name
  std::map<std::string, std::int64_t> case_counts;   ///< transition cases by status name
  std::size_t jobs = 0;
  std::size_t jobs_done = 0;     ///< < jobs when stopped early
  bool complete = true;          ///< false: stopped early, the file is OUT.part, marked partial
  std::string path;              ///< the file written
  double wall_s = 0;
};

/// Uncompressed size of the datasets a run of `spec` writes, bytes (the
/// file is smaller: chunks are deflated).
std::uint64_t estimated_output_bytes(const Spec& spec);

/// Number of static jobs of a spec (designs x airspeeds; 0 without a grid).
std::size_t static_job_count(const Spec& spec);

/// Runs the spec and writes `out_path` (first as `out_path`.part, renamed
/// when complete; a stopped run stays `.part`, marked partial). Throws
/// std::invalid_argument if the output exists and overwrite is off; a
/// failing job never stops the sweep (its points get status `error`).
RunSummary run_sweep(const Spec& spec, const std::string& out_path, const RunOptions& options = {});

}  // namespace tailsweep::jobs
