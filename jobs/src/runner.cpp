// The sweep runner: the job list on one TBB arena, each job isolated, its
// result recorded (tally, journal, writer, progress), then envelopes,
// comparisons and provenance.
#include "tailsweep/jobs/runner.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "output_lock.hpp"
#include "run_info.hpp"
#include "tailsweep/engine/comparison.hpp"
#include "tailsweep/engine/corridor.hpp"
#include "tailsweep/engine/envelope.hpp"
#include "tailsweep/engine/transition.hpp"
#include "tailsweep/jobs/job_list.hpp"
#include "tailsweep/jobs/build.hpp"
#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/jobs/progress.hpp"
#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/h5.hpp"
#include "tailsweep/outputs/schema.hpp"
#include "tailsweep/outputs/sweep_file.hpp"
#include "tally.hpp"

namespace tailsweep::jobs {

std::uint64_t estimated_output_bytes(const Spec& spec) {
  // Bytes per element of each dimension, from the schema the writer uses.
  using D = std::array<std::string_view, 1>;
  using outputs::bytes_per_element;
  static constexpr std::array<std::string_view, 3> kGrid{"design", "pitch", "airspeed"};
  static constexpr std::array<std::string_view, 2> kCommands{"case", "interval"};
  const std::uint64_t per_point = bytes_per_element("static", kGrid);
  const std::uint64_t per_sample = bytes_per_element("trajectories", D{"obs"});
  const std::uint64_t per_case = bytes_per_element("transitions", D{"case"}) +
                                 bytes_per_element("trajectories", D{"case"}) +
                                 (spec.has_static() ? bytes_per_element("comparison", D{"case"}) : 0);
  const std::uint64_t per_command = bytes_per_element("transitions", kCommands);
  std::uint64_t bytes = spec.boundary_only ? 0 : static_cast<std::uint64_t>(spec.point_count()) * per_point;
  for (const TransitionCaseSpec& c : spec.transitions) {
    const auto& o = c.options;
    const std::uint64_t steps = static_cast<std::uint64_t>(o.intervals) *
                                (o.substeps + (o.actuator == model::ActuatorMode::kDelay ? 1 : 0));
    bytes += spec.design_count() * ((steps + 1) * per_sample + per_case + per_command * o.intervals);
  }
  return bytes;
}

std::size_t static_job_count(const Spec& spec) { return JobList(spec).columns().size(); }

namespace {

using internal::Tally;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// fsync(2) of a file or folder; throws naming it.
void sync_to_disk(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open '" + path + "' to sync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error("cannot sync '" + path + "' to disk: " + std::strerror(e));
}

/// Refuses an output path that cannot be a file: a folder, a name ending in
/// '/', a file in a missing folder (created instead when `create`).
void check_output_path(const std::string& out_path, bool create) {
  namespace fs = std::filesystem;
  if (out_path.empty()) throw std::invalid_argument("output: empty path: give a file name such as out/sweep.h5");
  if (out_path.back() == '/')
    throw std::invalid_argument("output '" + out_path + "' ends in '/': give a file name, such as " + out_path +
                                "sweep.h5");
  if (fs::is_directory(out_path))
    throw std::invalid_argument("output '" + out_path + "' is a folder: give a file name, such as " + out_path +
                                "/sweep.h5");
  const fs::path parent = fs::path(out_path).parent_path();
  if (parent.empty() || fs::is_directory(parent)) return;
  if (fs::exists(parent))
    throw std::invalid_argument("output '" + out_path + "': '" + parent.string() + "' is not a folder");
  if (!create)
    throw std::invalid_argument("output '" + out_path + "': the folder '" + parent.string() +
                                "' does not exist; create it first");
  fs::create_directories(parent);
}

/// Runs `f`, its HDF5 errors prefixed with the file they concern.
RunSummary naming_the_file(const std::string& out_path, const std::function<RunSummary()>& f) {
  try {
    return f();
  } catch (const outputs::Error& e) {
    throw std::runtime_error("cannot write '" + out_path + ".part': " + e.what());
  }
}

/// A column of `error` points, for a job that threw.
std::vector<engine::TrimPoint> failed_column(std::size_t n) {
  engine::TrimPoint p;
  p.status = engine::TrimStatus::kError;
  p.alpha_out = p.alpha_in = p.elevon = p.thrust = p.flight_path = p.residual =
      std::numeric_limits<double>::quiet_NaN();
  return std::vector<engine::TrimPoint>(n, p);
}

/// The spec with its vehicle resolved to every parameter, so that a resume
/// needs no vehicle file.
std::string resolved_spec(const Spec& spec) {
  nlohmann::ordered_json j = spec.source;
  j["vehicle"] = model::vehicle_to_json(spec.base_vehicle);
  return j.dump();
}

outputs::StaticAxes static_axes(const Spec& spec) {
  outputs::StaticAxes axes;
  axes.airspeed_mps = spec.airspeed_mps;
  for (double p : spec.pitch_rad) axes.pitch_deg.push_back(model::rad_to_deg(p));
  axes.grid = !spec.boundary_only;
  return axes;
}

/// One execution of a spec's jobs into `part`: the jobs a resume reloaded
/// are recorded first, the rest run; each finished job is tallied,
/// journalled (when computed now), handed to the writer and counted.
class Execution {
 public:
  Execution(const Spec& spec, const std::string& part, const RunOptions& options, int threads, Journal& journal)
      : spec_(spec),
        jobs_(spec),
        axes_(static_axes(spec)),
        writer_(part, internal::output_designs(spec), axes_, outputs::TransitionAxes{jobs_.cases().size()}),
        journal_(journal),
        tally_(spec, jobs_),
        finished_(jobs_.size(), 0) {
    for (std::size_t d = 0; d < spec.design_count(); ++d) vehicles_.push_back(spec.design_vehicle(d));
    if (options.progress) start_progress(options, threads);
  }

  /// Records the jobs of a journal; returns how many. A record must fit
  /// the spec (its job in range and of its kind, its case of that job's
  /// design, its column of the grid's pitch count); the others are dropped
  /// with a notice on `notices`.
  std::size_t reload(JournalContents& preloaded, std::ostream& notices) {
    std::size_t n = 0, misfits = 0;
    for (auto& [job, c] : preloaded.transitions)
      if (job < jobs_.size() && jobs_[job].kind == JobKind::kTransition &&
          c.design == jobs_.cases()[jobs_[job].index].design && !finished_[job]) {
        record_case(jobs_[job].index, c, false, 0);
        finished_[job] = 1;
        ++n;
      } else {
        ++misfits;
      }
    for (auto& [job, column] : preloaded.columns)
      if (job < jobs_.size() && jobs_[job].kind == JobKind::kStaticColumn &&
          column.points.size() == spec_.pitch_rad.size() && !finished_[job]) {
        record_column(jobs_[job].index, std::move(column.points), std::move(column.message), false, 0);
        finished_[job] = 1;
        ++n;
      } else {
        ++misfits;
      }
    if (misfits > 0)
      notices << "tailsweep: " << misfits << " journal record(s) do not fit the spec (job, design or size out of "
              << "range): dropped, their jobs run again\n";
    done_ = n;
    return n;
  }

  /// Runs the jobs not finished on `threads` threads, until done or
  /// `stop`; returns whether every job finished.
  bool run(int threads, const std::atomic<bool>* stop) {
    tbb::task_arena arena(threads);
    // Self-scheduling in job order: every worker task takes the next job, so
    // the long transition jobs (first in the order) start first and the short
    // static columns fill in behind them (longest-first balancing).
    std::atomic<std::size_t> next{0};
    arena.execute([&] {
      tbb::task_group workers;
      for (int t = 0; t < threads; ++t)
        workers.run([&] {
          for (std::size_t j = next++; j < jobs_.size(); j = next++) {
            if (stop && stop->load()) return;
            if (finished_[j]) continue;
            const Job job = jobs_[j];
            if (job.kind == JobKind::kTransition) run_case(job.index);
            else run_column(job.index);
            done_.fetch_add(1, std::memory_order_relaxed);
          }
        });
      workers.wait();
    });
    progress_.reset();
    journal_.sync();
    return done_.load() == jobs_.size();
  }

  /// Envelopes and comparisons (of a complete run), provenance; closes the file.
  RunSummary finish(bool complete, const std::string& started, double wall_s, int threads) {
    const bool grid = !jobs_.columns().empty();
    // The corridor: every pitch row's trimmable intervals, ends solved exactly (rows in parallel).
    std::vector<std::vector<std::vector<engine::AirspeedInterval>>> rows;
    if (grid && complete) {
      rows = corridor_rows(threads);
      for (std::size_t d = 0; d < spec_.design_count(); ++d)  // a grid cut short by time_limit has none
        if (!tally_.cut_short(d)) writer_.submit_envelope(d, engine::make_envelope(axes_.pitch_deg, rows[d]));
    }
    // Samples within half an airspeed step of an interval of their nearest
    // pitch row count as inside: the grid resolves the envelope no finer.
    double half_step = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a + 1 < spec_.airspeed_mps.size(); ++a)
      half_step = std::min(half_step, 0.5 * std::abs(spec_.airspeed_mps[a + 1] - spec_.airspeed_mps[a]));
    if (!std::isfinite(half_step)) half_step = 0.0;
    const std::vector<internal::Path>& paths = tally_.paths();
    for (std::size_t c = 0; c < paths.size() && complete; ++c) {
      if (paths[c].airspeed.empty()) continue;  // the case failed before it had a trajectory
      const std::size_t d = jobs_.cases()[c].design;
      if (tally_.cut_short(d)) continue;  // no envelope to compare with
      writer_.submit_comparison(c, engine::compare_with_envelope(vehicles_[d], spec_.trim, paths[c].airspeed,
                                                                 paths[c].pitch, spec_.pitch_rad, rows[d], half_step));
    }
    RunSummary summary;
    summary.jobs = jobs_.size();
    summary.jobs_done = done_.load();
    summary.complete = complete;
    summary.point_counts = tally_.point_counts();
    summary.case_counts = tally_.case_counts();
    summary.wall_s = wall_s;
    writer_.finish(internal::run_info(spec_, tally_, started, wall_s, threads, complete));
    return summary;
  }

 private:
  /// The trimmable intervals of every design's pitch rows ([design][pitch])
  /// from the tally's classified grid and trims, refined to exact ends in
  /// parallel on `threads` workers. Airspeeds in increasing order.
  std::vector<std::vector<std::vector<engine::AirspeedInterval>>> corridor_rows(int threads) const {
    const std::size_t n_air = spec_.airspeed_mps.size();
    const std::size_t n_pitch = spec_.pitch_rad.size();
    const std::size_t n_design = spec_.design_count();
    const bool ascending = n_air < 2 || spec_.airspeed_mps[1] > spec_.airspeed_mps[0];
    std::vector<double> airspeed(spec_.airspeed_mps);
    if (!ascending) std::reverse(airspeed.begin(), airspeed.end());
    std::vector<std::vector<std::vector<engine::AirspeedInterval>>> rows(
        n_design, std::vector<std::vector<engine::AirspeedInterval>>(n_pitch));
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, n_design * n_pitch, [&](std::size_t job) {
        const std::size_t d = job / n_pitch, p = job % n_pitch;
        const auto& trimmed = tally_.trimmed(d);
        const auto& roots = tally_.roots(d);
        std::vector<std::uint8_t> row(trimmed.begin() + p * n_air, trimmed.begin() + (p + 1) * n_air);
        std::vector<engine::TrimVariables> row_roots(roots.begin() + p * n_air, roots.begin() + (p + 1) * n_air);
        if (!ascending) {
          std::reverse(row.begin(), row.end());
          std::reverse(row_roots.begin(), row_roots.end());
        }
        rows[d][p] = engine::row_intervals(vehicles_[d], spec_.trim, spec_.pitch_rad[p], airspeed, row, row_roots);
      });
    });
    return rows;
  }

  void start_progress(const RunOptions& options, int threads) {
    std::ostream& err = options.progress_stream ? *options.progress_stream : std::cerr;
    const bool tty = options.progress_stream == nullptr && is_terminal(2);
    const std::size_t n_cases = jobs_.cases().size(), n_columns = jobs_.columns().size();
    // Static-only sweeps count trim points, mixed ones jobs of each kind
    // (the ETA weights each kind by its measured cost).
    std::vector<ProgressKind> kinds;
    if (n_cases) kinds.push_back({"transitions", n_cases});
    if (n_columns) kinds.push_back({n_cases ? "static" : "points", n_cases ? n_columns : spec_.point_count()});
    progress_.emplace(err, n_cases ? "jobs" : "points", std::move(kinds), threads, tty,
                      std::chrono::milliseconds(tty ? 200 : 5000));
  }

  void record_case(std::size_t c, const outputs::TransitionCase& out, bool fresh, double busy_s) {
    tally_.record_case(c, out);
    if (fresh) journal_.append_transition(jobs_.case_job(c), out);
    writer_.submit_transition(c, out);
    if (progress_) {
      if (fresh) progress_->add(0, 1, busy_s);
      else progress_->add_reloaded(0, 1);
      if (out.result.status != engine::TransitionStatus::kConverged) progress_->add_failed(1);
    }
  }

  void record_column(std::size_t k, std::vector<engine::TrimPoint> column, std::string message, bool fresh,
                     double busy_s) {
    if (fresh) journal_.append_column(jobs_.column_job(k), column, message);
    const std::int64_t errors = tally_.record_column(k, column, std::move(message));
    const ColumnRow row = jobs_.columns()[k];
    writer_.submit_static_column(row.design, row.airspeed, std::move(column));
    if (progress_) {
      const std::size_t kind = jobs_.cases().empty() ? 0 : 1;
      const std::uint64_t units = jobs_.cases().empty() ? spec_.pitch_rad.size() : 1;
      if (fresh) progress_->add(kind, units, busy_s);
      else progress_->add_reloaded(kind, units);
      if (errors > 0) progress_->add_failed(static_cast<std::uint64_t>(errors));
    }
  }

  void run_case(std::size_t c) {
    const CaseRow row = jobs_.cases()[c];
    const TransitionCaseSpec& cs = spec_.transitions[row.transition];
    outputs::TransitionCase out{row.design, cs.options.objective, cs.options.actuator, cs.options.initial,
                                cs.target_value, {}};
    const auto t_job = std::chrono::steady_clock::now();
    try {
      out.result = engine::solve_transition(vehicles_[row.design], cs.options);
    } catch (const std::exception& e) {
      out.result.status = engine::TransitionStatus::kError;
      out.result.message = e.what();
    }
    record_case(c, out, true, seconds_since(t_job));
  }

  void run_column(std::size_t k) {
    const ColumnRow row = jobs_.columns()[k];
    const std::size_t n_pitch = spec_.pitch_rad.size();
    std::vector<engine::TrimPoint> column;
    std::string message;
    const std::string where = "design " + std::to_string(row.design) + ", airspeed " +
                              std::to_string(spec_.airspeed_mps[row.airspeed]) + " m/s: ";
    const auto t_job = std::chrono::steady_clock::now();
    try {
      column = engine::trim_airspeed_column(vehicles_[row.design], spec_.airspeed_mps[row.airspeed], spec_.pitch_rad,
                                            spec_.trim, static_cast<std::uint64_t>(k) * n_pitch);
      const auto count = [&](engine::TrimStatus s) {
        return std::count_if(column.begin(), column.end(), [s](const engine::TrimPoint& p) { return p.status == s; });
      };
      if (const auto errors = count(engine::TrimStatus::kError); errors > 0)
        message = where + std::to_string(errors) + " point(s) with a non-finite residual";
      else if (const auto late = count(engine::TrimStatus::kTimeLimit); late > 0)
        message = where + "trim.time_limit (" + std::to_string(spec_.trim.time_limit_s) + " s) reached, " +
                  std::to_string(late) + " pitch(es) not decided (status time_limit); no envelope for the design";
    } catch (const std::exception& e) {
      column = failed_column(n_pitch);
      message = where + e.what();
    }
    record_column(k, std::move(column), std::move(message), true, seconds_since(t_job));
  }

  const Spec& spec_;
  const JobList jobs_;
  const outputs::StaticAxes axes_;
  outputs::SweepWriter writer_;
  Journal& journal_;
  Tally tally_;
  std::vector<model::Vehicle> vehicles_;
  std::optional<Progress> progress_;
  std::vector<char> finished_;  // by job: reloaded from the journal
  std::atomic<std::size_t> done_{0};
};

/// Runs every job of `spec` not in `preloaded` (which a resume reloaded from
/// the journal), journals each finished one, writes the file.
RunSummary execute(const Spec& spec, const std::string& out_path, const RunOptions& options,
                   JournalContents preloaded, Journal& journal) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string started = internal::iso_utc_now();
  const std::string part = out_path + ".part";
  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  Execution execution(spec, part, options, threads, journal);
  const std::size_t reloaded =
      execution.reload(preloaded, options.notice_stream ? *options.notice_stream : std::cerr);
  const bool complete = execution.run(threads, options.stop);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunSummary summary = execution.finish(complete, started, wall_s, threads);
  summary.jobs_reloaded = reloaded;
  summary.path = complete ? out_path : part;
  if (complete) {
    namespace fs = std::filesystem;
    sync_to_disk(part, O_RDONLY);  // the data, before the name says complete
    fs::rename(part, out_path);
    sync_to_disk(fs::path(out_path).parent_path().empty() ? "." : fs::path(out_path).parent_path().string(),
                 O_RDONLY | O_DIRECTORY);  // the rename itself
  }
  return summary;
}

}  // namespace

std::string journal_path(const std::string& out_path) { return out_path + ".journal"; }

RunSummary run_sweep(const Spec& spec, const std::string& out_path, const RunOptions& options) {
  check_output_path(out_path, options.create_directory);
  const internal::OutputLock lock(out_path);
  if (std::filesystem::exists(out_path) && !options.overwrite)
    throw std::invalid_argument("output '" + out_path + "' exists; pass --overwrite to replace it");
  const std::string jpath = journal_path(out_path);
  if (std::filesystem::exists(jpath)) {
    std::string held;
    try {
      const JournalContents old = Journal::read(jpath);
      held = std::to_string(old.columns.size() + old.transitions.size()) + " finished job(s)";
    } catch (const std::runtime_error&) {
      held = "no readable job";
    }
    if (!options.overwrite)
      throw std::invalid_argument("'" + jpath + "' holds " + held + " of an interrupted run; continue it with: " +
                                  "tailsweep resume " + out_path + " (or pass --overwrite to discard them)");
    (options.notice_stream ? *options.notice_stream : std::cerr)
        << "tailsweep: --overwrite: discarding '" << jpath << "' (" << held << " of an interrupted run)\n";
  }
  RunSummary s;
  {
    Journal journal(jpath, spec.source.dump(), resolved_spec(spec));
    s = naming_the_file(out_path, [&] { return execute(spec, out_path, options, {}, journal); });
  }
  if (s.complete) std::filesystem::remove(journal_path(out_path));
  return s;
}

RunSummary resume_sweep(const std::string& out_path, const RunOptions& options) {
  check_output_path(out_path, false);
  const internal::OutputLock lock(out_path);
  const std::string jpath = journal_path(out_path);
  if (!std::filesystem::exists(jpath)) {
    if (std::filesystem::exists(out_path))
      throw std::invalid_argument("'" + out_path + "' has no journal: it finished (tailsweep info shows it); nothing to resume");
    throw std::invalid_argument("no run to resume at '" + out_path + "': neither it nor '" + jpath + "' exists");
  }
  JournalContents contents = Journal::read(jpath);
  std::ostream& notices = options.notice_stream ? *options.notice_stream : std::cerr;
  if (contents.dropped_records > 0)
    notices << "tailsweep: '" << jpath << "': " << contents.dropped_records
            << " damaged record(s) (checksum or values out of range) dropped; their jobs run again\n";
  if (contents.discarded_bytes > 0)
    notices << "tailsweep: '" << jpath << "': a torn last record (" << contents.discarded_bytes
            << " bytes, the job being written when the run died) dropped; it runs again\n";
  if (contents.build_id != build_id())
    notices << "tailsweep: '" << jpath << "' was written by " << contents.build_id << "; resuming with "
            << build_id() << "\n";
  Spec spec = parse_spec(nlohmann::ordered_json::parse(contents.spec_resolved), SpecOptions{.allow_large = true});
  spec.source = nlohmann::ordered_json::parse(contents.spec_source);
  RunSummary s;
  {
    Journal journal(jpath);  // appends after the last intact record
    s = naming_the_file(out_path, [&] { return execute(spec, out_path, options, std::move(contents), journal); });
  }
  if (s.complete) std::filesystem::remove(jpath);
  return s;
}

}  // namespace tailsweep::jobs
