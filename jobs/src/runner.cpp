// The sweep runner: job list, TBB arena, per-job isolation, envelopes and
// provenance.
#include "tailsweep/jobs/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "build_info.hpp"
#include "tailsweep/engine/comparison.hpp"
#include "tailsweep/engine/envelope.hpp"
#include "tailsweep/engine/transition.hpp"
#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/jobs/progress.hpp"
#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/schema.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::jobs {
namespace {

std::string iso_utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {0};
  return ::gethostname(buf, sizeof buf - 1) == 0 ? buf : "unknown";
}

outputs::DesignTable design_table(const Spec& s) {
  outputs::DesignTable t;
  t.count = s.design_count();
  for (std::size_t k = 0; k < s.designs.parameters.size(); ++k) {
    t.names.emplace_back(s.designs.parameters[k]->key);
    t.units.emplace_back(s.designs.parameters[k]->unit);
    t.values.push_back(s.designs.values[k]);
  }
  return t;
}

/// A column of `error` points, for a job that threw.
std::vector<engine::TrimPoint> failed_column(std::size_t n) {
  engine::TrimPoint p;
  p.status = engine::TrimStatus::kError;
  p.alpha_out = p.alpha_in = p.elevon = p.thrust = p.flight_path = p.residual =
      std::numeric_limits<double>::quiet_NaN();
  return std::vector<engine::TrimPoint>(n, p);
}

}  // namespace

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

std::size_t static_job_count(const Spec& spec) {
  return spec.has_static() ? spec.design_count() * spec.airspeed_mps.size() : 0;
}

namespace {

/// The spec with its vehicle resolved to every parameter, so that a resume
/// needs no vehicle file.
std::string resolved_spec(const Spec& spec) {
  nlohmann::ordered_json j = spec.source;
  j["vehicle"] = model::vehicle_to_json(spec.base_vehicle);
  return j.dump();
}

/// Runs every job of `spec` not in `preloaded` (which a resume reloaded from
/// the journal), journals each finished one, writes the file.
RunSummary execute(const Spec& spec, const std::string& out_path, const RunOptions& options,
                   JournalContents preloaded, Journal& journal) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string started = iso_utc_now();
  const std::string part = out_path + ".part";
  std::size_t summary_reloaded = 0;

  const std::size_t n_design = spec.design_count();
  const std::size_t n_air = spec.airspeed_mps.size();
  const std::size_t n_pitch = spec.pitch_rad.size();
  const std::size_t n_static = static_job_count(spec);
  const std::size_t n_cases = spec.transition_count();
  const std::size_t n_jobs = n_cases + n_static;  // job j < n_cases: transition j; else a static column

  outputs::StaticAxes axes;
  axes.airspeed_mps = spec.airspeed_mps;
  for (double p : spec.pitch_rad) axes.pitch_deg.push_back(model::rad_to_deg(p));
  outputs::SweepWriter writer(part, design_table(spec), axes, outputs::TransitionAxes{n_cases});

  std::vector<model::Vehicle> vehicles(n_design);
  for (std::size_t d = 0; d < n_design; ++d) vehicles[d] = spec.design_vehicle(d);
  // trimmed[d][p * n_air + a], written by the job owning (d, a) only.
  std::vector<std::vector<std::uint8_t>> trimmed(n_design, std::vector<std::uint8_t>(n_pitch * n_air, 0));
  std::vector<std::array<std::int64_t, enum_count<engine::TrimStatus>>> counts(n_static, std::array<std::int64_t, enum_count<engine::TrimStatus>>{});
  std::vector<engine::TransitionStatus> case_status(n_cases, engine::TransitionStatus::kNotRun);
  // Each case's (airspeed, pitch) path, for the static-versus-dynamic comparison.
  std::vector<std::pair<std::vector<double>, std::vector<double>>> paths(n_static ? n_cases : 0);

  std::ostream& err = options.progress_stream ? *options.progress_stream : std::cerr;
  std::optional<Progress> progress;
  if (options.progress) {
    const bool tty = options.progress_stream == nullptr && is_terminal(2);
    // Static-only sweeps count trim points, mixed ones count jobs.
    progress.emplace(err, n_cases ? "jobs" : "points", n_cases ? n_jobs : spec.point_count(), tty,
                     std::chrono::milliseconds(tty ? 200 : 5000));
  }

  // Bookkeeping of a finished job (computed now or reloaded): counts, the
  // envelope flags, the comparison path, the writer, the journal, progress.
  std::atomic<std::size_t> cases_done{0}, columns_done{0};
  if (progress && n_cases && n_static)
    progress->set_detail([&] {
      return "transitions " + std::to_string(cases_done.load()) + "/" + std::to_string(n_cases) + ", static " +
             std::to_string(columns_done.load()) + "/" + std::to_string(n_static);
    });
  const auto record_transition = [&](std::size_t c, const outputs::TransitionCase& out, bool fresh) {
    ++cases_done;
    case_status[c] = out.result.status;
    if (!paths.empty()) {
      paths[c].first = out.result.trajectory.airspeed;
      for (const auto& s : out.result.trajectory.state) paths[c].second.push_back(s[model::kTheta]);
    }
    if (fresh) journal.append_transition(c, out);
    writer.submit_transition(c, out);
    if (progress) {
      progress->add(1);
      if (out.result.status != engine::TransitionStatus::kConverged) progress->add_failed(1);
    }
  };
  std::vector<std::string> column_messages(n_static);  // why a static job failed, by job
  const auto record_column = [&](std::size_t job, std::vector<engine::TrimPoint> column, std::string message,
                                 bool fresh) {
    ++columns_done;
    const std::size_t d = job / n_air;
    const std::size_t a = job % n_air;
    for (std::size_t p = 0; p < n_pitch; ++p) {
      trimmed[d][p * n_air + a] = column[p].status == engine::TrimStatus::kTrimmed;
      ++counts[job][static_cast<int>(column[p].status)];
    }
    if (fresh) journal.append_column(n_cases + job, column, message);
    column_messages[job] = std::move(message);
    writer.submit_static_column(d, a, std::move(column));
    if (progress) {
      progress->add(n_cases ? 1 : n_pitch);
      if (const std::int64_t errors = counts[job][static_cast<int>(engine::TrimStatus::kError)]; errors > 0)
        progress->add_failed(static_cast<std::uint64_t>(errors));
    }
  };
  const auto run_transition = [&](std::size_t c) {
    const std::size_t per_design = spec.transitions.size();
    const std::size_t d = c / per_design;
    const TransitionCaseSpec& cs = spec.transitions[c % per_design];
    outputs::TransitionCase out{d, cs.options.objective, cs.options.actuator, cs.options.initial, cs.target_value, {}};
    try {
      out.result = engine::solve_transition(vehicles[d], cs.options);
    } catch (const std::exception& e) {
      out.result.status = engine::TransitionStatus::kError;
      out.result.message = e.what();
    }
    record_transition(c, out, true);
  };
  const auto run_column = [&](std::size_t job) {
    const std::size_t d = job / n_air;
    const std::size_t a = job % n_air;
    std::vector<engine::TrimPoint> column;
    std::string message;
    const std::string where = "design " + std::to_string(d) + ", airspeed " + std::to_string(spec.airspeed_mps[a]) + " m/s: ";
    try {
      column = engine::trim_airspeed_column(vehicles[d], spec.airspeed_mps[a], spec.pitch_rad, spec.trim,
                                            static_cast<std::uint64_t>(job) * n_pitch);
      const auto errors = std::count_if(column.begin(), column.end(),
                                        [](const engine::TrimPoint& p) { return p.status == engine::TrimStatus::kError; });
      if (errors > 0) message = where + std::to_string(errors) + " point(s) with a non-finite residual";
    } catch (const std::exception& e) {
      column = failed_column(n_pitch);
      message = where + e.what();
    }
    record_column(job, std::move(column), std::move(message), true);
  };

  // Jobs a resume reloaded: recorded first, skipped below.
  std::vector<char> finished(n_jobs, 0);
  std::atomic<std::size_t> done{0};
  for (auto& [job, c] : preloaded.transitions)
    if (job < n_cases && !finished[job]) {
      record_transition(job, c, false);
      finished[job] = 1;
      ++done;
    }
  for (auto& [job, column] : preloaded.columns)
    if (job >= n_cases && job < n_jobs && column.points.size() == n_pitch && !finished[job]) {
      record_column(job - n_cases, std::move(column.points), std::move(column.message), false);
      finished[job] = 1;
      ++done;
    }
  summary_reloaded = done.load();

  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  // Self-scheduling in job order: every worker task takes the next job, so
  // the long transition jobs (first in the order) start first and the short
  // static columns fill in behind them (longest-first balancing).
  std::atomic<std::size_t> next{0};
  arena.execute([&] {
    tbb::task_group workers;
    for (int t = 0; t < threads; ++t)
      workers.run([&] {
        for (std::size_t job = next++; job < n_jobs; job = next++) {
          if (options.stop && options.stop->load()) return;
          if (finished[job]) continue;
          if (job < n_cases)
            run_transition(job);
          else
            run_column(job - n_cases);
          done.fetch_add(1, std::memory_order_relaxed);
        }
      });
    workers.wait();
  });
  const bool complete = done.load() == n_jobs;
  progress.reset();
  journal.sync();

  for (std::size_t d = 0; d < n_design && n_static && complete; ++d)
    writer.submit_envelope(d, engine::extract_envelope(trimmed[d], axes.pitch_deg, spec.airspeed_mps));
  for (std::size_t c = 0; c < paths.size() && complete; ++c) {
    if (paths[c].first.empty()) continue;  // the case failed before it had a trajectory
    const std::size_t d = c / spec.transitions.size();
    writer.submit_comparison(c, engine::compare_with_envelope(paths[c].first, paths[c].second, trimmed[d],
                                                              spec.pitch_rad, spec.airspeed_mps));
  }

  RunSummary summary;
  summary.jobs = n_jobs;
  summary.jobs_done = done.load();
  summary.jobs_reloaded = summary_reloaded;
  summary.complete = complete;
  std::array<std::int64_t, enum_count<engine::TrimStatus>> total{};
  for (const auto& c : counts)
    for (std::size_t i = 0; i < total.size(); ++i) total[i] += c[i];
  if (n_static)
    for (std::size_t i = 1; i < total.size(); ++i) summary.point_counts[std::string(to_string(static_cast<engine::TrimStatus>(i)))] = total[i];
  for (engine::TransitionStatus st : case_status) ++summary.case_counts[std::string(to_string(st))];
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  outputs::RunInfo info;
  info.title = spec.title;
  info.source = std::string("tailsweep ") + build::kVersion + " (" + build::kGitSha + ")";
  info.spec_json = spec.source.dump(2);
  info.vehicle_json = model::vehicle_to_json(spec.base_vehicle).dump(2);
  info.build = std::string(build::kCompiler) + "; " + build::kFlags;
  info.host = host_name();
  info.started = started;
  info.finished = iso_utc_now();
  info.seed = spec.seed;
  info.threads = threads;
  info.wall_s = summary.wall_s;
  info.job_counts = summary.point_counts;
  for (const auto& [status, n] : summary.case_counts) info.job_counts["transition_" + status] = n;
  info.complete = complete;
  for (std::string& m : column_messages)
    if (!m.empty()) info.failures.push_back(std::move(m));
  writer.finish(info);
  summary.path = complete ? out_path : part;
  if (complete) fs::rename(part, out_path);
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
