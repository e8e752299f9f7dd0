// The sweep runner: the job list on one TBB arena, each job isolated, its
// result recorded (tally, journal, writer, progress), then envelopes,
// comparisons and provenance.
#include "tailsweep/jobs/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "run_info.hpp"
#include "tailsweep/engine/comparison.hpp"
#include "tailsweep/engine/envelope.hpp"
#include "tailsweep/engine/transition.hpp"
#include "tailsweep/jobs/job_list.hpp"
#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/jobs/progress.hpp"
#include "tailsweep/model/units.hpp"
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
  std::uint64_t bytes = static_cast<std::uint64_t>(spec.point_count()) * per_point;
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
  return axes;
}

/// One execution of a spec's jobs into `part`: the jobs a resume reloaded
/// are recorded first, the rest run; each finished job is tallied,
/// journalled (when computed now), handed to the writer and counted.
class Execution {
 public:
  Execution(const Spec& spec, const std::string& part, const RunOptions& options, Journal& journal)
      : spec_(spec),
        jobs_(spec),
        axes_(static_axes(spec)),
        writer_(part, internal::output_designs(spec), axes_, outputs::TransitionAxes{jobs_.cases().size()}),
        journal_(journal),
        tally_(spec, jobs_),
        finished_(jobs_.size(), 0) {
    for (std::size_t d = 0; d < spec.design_count(); ++d) vehicles_.push_back(spec.design_vehicle(d));
    if (options.progress) start_progress(options);
  }

  /// Records the jobs of a journal; returns how many.
  std::size_t reload(JournalContents& preloaded) {
    std::size_t n = 0;
    for (auto& [job, c] : preloaded.transitions)
      if (job < jobs_.size() && jobs_[job].kind == JobKind::kTransition && !finished_[job]) {
        record_case(jobs_[job].index, c, false);
        finished_[job] = 1;
        ++n;
      }
    for (auto& [job, column] : preloaded.columns)
      if (job < jobs_.size() && jobs_[job].kind == JobKind::kStaticColumn &&
          column.points.size() == spec_.pitch_rad.size() && !finished_[job]) {
        record_column(jobs_[job].index, std::move(column.points), std::move(column.message), false);
        finished_[job] = 1;
        ++n;
      }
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
    for (std::size_t d = 0; d < spec_.design_count() && grid && complete; ++d)
      writer_.submit_envelope(d, engine::extract_envelope(tally_.trimmed(d), axes_.pitch_deg, spec_.airspeed_mps));
    const std::vector<internal::Path>& paths = tally_.paths();
    for (std::size_t c = 0; c < paths.size() && complete; ++c) {
      if (paths[c].airspeed.empty()) continue;  // the case failed before it had a trajectory
      writer_.submit_comparison(c, engine::compare_with_envelope(paths[c].airspeed, paths[c].pitch,
                                                                 tally_.trimmed(jobs_.cases()[c].design),
                                                                 spec_.pitch_rad, spec_.airspeed_mps));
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
  void start_progress(const RunOptions& options) {
    std::ostream& err = options.progress_stream ? *options.progress_stream : std::cerr;
    const bool tty = options.progress_stream == nullptr && is_terminal(2);
    const std::size_t n_cases = jobs_.cases().size(), n_columns = jobs_.columns().size();
    // Static-only sweeps count trim points, mixed ones count jobs.
    progress_.emplace(err, n_cases ? "jobs" : "points", n_cases ? jobs_.size() : spec_.point_count(), tty,
                      std::chrono::milliseconds(tty ? 200 : 5000));
    if (n_cases && n_columns)
      progress_->set_detail([this, n_cases, n_columns] {
        return "transitions " + std::to_string(tally_.cases_done()) + "/" + std::to_string(n_cases) + ", static " +
               std::to_string(tally_.columns_done()) + "/" + std::to_string(n_columns);
      });
  }

  void record_case(std::size_t c, const outputs::TransitionCase& out, bool fresh) {
    tally_.record_case(c, out);
    if (fresh) journal_.append_transition(jobs_.case_job(c), out);
    writer_.submit_transition(c, out);
    if (progress_) {
      progress_->add(1);
      if (out.result.status != engine::TransitionStatus::kConverged) progress_->add_failed(1);
    }
  }

  void record_column(std::size_t k, std::vector<engine::TrimPoint> column, std::string message, bool fresh) {
    if (fresh) journal_.append_column(jobs_.column_job(k), column, message);
    const std::int64_t errors = tally_.record_column(k, column, std::move(message));
    const ColumnRow row = jobs_.columns()[k];
    writer_.submit_static_column(row.design, row.airspeed, std::move(column));
    if (progress_) {
      progress_->add(jobs_.cases().empty() ? spec_.pitch_rad.size() : 1);
      if (errors > 0) progress_->add_failed(static_cast<std::uint64_t>(errors));
    }
  }

  void run_case(std::size_t c) {
    const CaseRow row = jobs_.cases()[c];
    const TransitionCaseSpec& cs = spec_.transitions[row.transition];
    outputs::TransitionCase out{row.design, cs.options.objective, cs.options.actuator, cs.options.initial,
                                cs.target_value, {}};
    try {
      out.result = engine::solve_transition(vehicles_[row.design], cs.options);
    } catch (const std::exception& e) {
      out.result.status = engine::TransitionStatus::kError;
      out.result.message = e.what();
    }
    record_case(c, out, true);
  }

  void run_column(std::size_t k) {
    const ColumnRow row = jobs_.columns()[k];
    const std::size_t n_pitch = spec_.pitch_rad.size();
    std::vector<engine::TrimPoint> column;
    std::string message;
    const std::string where = "design " + std::to_string(row.design) + ", airspeed " +
                              std::to_string(spec_.airspeed_mps[row.airspeed]) + " m/s: ";
    try {
      column = engine::trim_airspeed_column(vehicles_[row.design], spec_.airspeed_mps[row.airspeed], spec_.pitch_rad,
                                            spec_.trim, static_cast<std::uint64_t>(k) * n_pitch);
      const auto errors = std::count_if(column.begin(), column.end(),
                                        [](const engine::TrimPoint& p) { return p.status == engine::TrimStatus::kError; });
      if (errors > 0) message = where + std::to_string(errors) + " point(s) with a non-finite residual";
    } catch (const std::exception& e) {
      column = failed_column(n_pitch);
      message = where + e.what();
    }
    record_column(k, std::move(column), std::move(message), true);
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
  Execution execution(spec, part, options, journal);
  const std::size_t reloaded = execution.reload(preloaded);
  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  const bool complete = execution.run(threads, options.stop);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunSummary summary = execution.finish(complete, started, wall_s, threads);
  summary.jobs_reloaded = reloaded;
  summary.path = complete ? out_path : part;
  if (complete) std::filesystem::rename(part, out_path);
  return summary;
}

}  // namespace

std::string journal_path(const std::string& out_path) { return out_path + ".journal"; }

RunSummary run_sweep(const Spec& spec, const std::string& out_path, const RunOptions& options) {
  if (std::filesystem::exists(out_path) && !options.overwrite)
    throw std::invalid_argument("output '" + out_path + "' exists; pass --overwrite to replace it");
  if (std::filesystem::path(out_path).has_parent_path())
    std::filesystem::create_directories(std::filesystem::path(out_path).parent_path());
  RunSummary s;
  {
    Journal journal(journal_path(out_path), spec.source.dump(), resolved_spec(spec));
    s = execute(spec, out_path, options, {}, journal);
  }
  if (s.complete) std::filesystem::remove(journal_path(out_path));
  return s;
}

RunSummary resume_sweep(const std::string& out_path, const RunOptions& options) {
  const std::string jpath = journal_path(out_path);
  if (!std::filesystem::exists(jpath)) {
    if (std::filesystem::exists(out_path))
      throw std::invalid_argument("'" + out_path + "' has no journal: it finished (tailsweep info shows it); nothing to resume");
    throw std::invalid_argument("no run to resume at '" + out_path + "': neither it nor '" + jpath + "' exists");
  }
  JournalContents contents = Journal::read(jpath);
  Spec spec = parse_spec(nlohmann::ordered_json::parse(contents.spec_resolved), SpecOptions{.allow_large = true});
  spec.source = nlohmann::ordered_json::parse(contents.spec_source);
  RunSummary s;
  {
    Journal journal(jpath);  // appends after the last intact record
    s = execute(spec, out_path, options, std::move(contents), journal);
  }
  if (s.complete) std::filesystem::remove(jpath);
  return s;
}

}  // namespace tailsweep::jobs
