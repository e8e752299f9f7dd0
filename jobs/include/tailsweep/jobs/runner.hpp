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

#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace tailsweep::jobs {

struct RunOptions {
  int threads = 0;             ///< worker threads; 0 = all cores
  bool overwrite = false;      ///< replace an existing output file
  bool progress = true;        ///< progress line on `progress_stream`
  std::ostream* progress_stream = nullptr;  ///< nullptr: std::cerr
  /// Notices that are not progress (a discarded journal, dropped journal
  /// records); nullptr: std::cerr.
  std::ostream* notice_stream = nullptr;
  /// Create the output's missing folder (the default output, out/); an
  /// explicit output into a missing folder is refused.
  bool create_directory = false;
  /// When set (e.g. from a SIGINT handler), no further job starts; the jobs
  /// in flight finish and the file is closed as a partial run.
  const std::atomic<bool>* stop = nullptr;
  /// Compute only this shard of the jobs (balanced by expected cost); the
  /// file says which shard of which spec it holds.
  Shard shard{};
  /// Earlier sweep files: every job whose identity is found in one is
  /// copied from there, not computed (run --reuse).
  std::vector<std::string> reuse{};
};

struct RunSummary {
  std::map<std::string, std::int64_t> point_counts;  ///< trim points by status name
  std::map<std::string, std::int64_t> case_counts;   ///< transition cases by status name
  std::size_t jobs = 0;
  std::size_t jobs_done = 0;     ///< < jobs when stopped early
  std::size_t jobs_reloaded = 0; ///< finished jobs a resume took from the journal
  std::size_t jobs_reused = 0;   ///< jobs copied from RunOptions::reuse files (or merged parts)
  std::size_t jobs_skipped = 0;  ///< jobs of those files skipped for another engine result version
  std::size_t jobs_in_shard = 0; ///< jobs this run computes (all of them without a shard)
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
/// when complete; a stopped run stays `.part`, marked partial). Every
/// finished job is journalled in `out_path`.journal (removed when the run
/// completes), so that a killed run can be resumed. The output is locked
/// (`out_path`.lock) for the whole run. Throws std::invalid_argument if the
/// output path is a folder, ends in '/' or lies in a missing folder (unless
/// create_directory), if the output or the journal of an interrupted run
/// exists and overwrite is off; std::runtime_error if another process holds
/// the lock. A failing job never stops the sweep (its points get status
/// `error`).
RunSummary run_sweep(const Spec& spec, const std::string& out_path, const RunOptions& options = {});

/// Finishes an interrupted or killed run of `out_path` from its journal: the
/// spec stored there, the jobs finished there reloaded (a torn last record
/// dropped), the rest run, the file rebuilt. Throws std::invalid_argument if
/// there is nothing to resume, std::runtime_error for a corrupt journal or
/// when another process holds the output's lock.
RunSummary resume_sweep(const std::string& out_path, const RunOptions& options = {});

/// How many jobs of `spec` the sweep files `files` hold by identity
/// (validate --reuse); notices of skipped files on `notices`.
struct ReuseCount {
  std::size_t reusable = 0, jobs = 0, skipped = 0;
};
ReuseCount count_reusable(const Spec& spec, const std::vector<std::string>& files, std::ostream& notices);

struct MergeOptions {
  RunOptions run;              ///< threads, overwrite, progress, notices of the assembling run
  bool allow_partial = false;  ///< write what the parts hold, marked partial, for resume to finish
};

/// Assembles the shard files `parts` of one spec into `out_path`, the file
/// a single run of the spec writes (wall times aside). Throws
/// std::invalid_argument naming the part when the parts are of different
/// specs or engine result versions, a shard is given twice or (without
/// allow_partial) a shard is missing or unfinished. With allow_partial,
/// the missing jobs are left to `tailsweep resume out_path`.
RunSummary merge_sweeps(const std::vector<std::string>& parts, const std::string& out_path,
                        const MergeOptions& options);

/// The journal of a run writing `out_path`.
std::string journal_path(const std::string& out_path);

}  // namespace tailsweep::jobs
