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
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "compute.hpp"
#include "distribute.hpp"
#include "output_lock.hpp"
#include "reuse.hpp"
#include "run_info.hpp"
#include "sensitivities.hpp"
#include "shards.hpp"
#include "sobol_outputs.hpp"
#include "tsan_edges.hpp"
#include "tailsweep/engine/result_version.hpp"
#include "tailsweep/engine/comparison.hpp"
#include "tailsweep/engine/corridor.hpp"
#include "tailsweep/engine/envelope.hpp"
#include "tailsweep/engine/transition.hpp"
#include "tailsweep/jobs/job_identity.hpp"
#include "tailsweep/jobs/job_list.hpp"
#include "tailsweep/jobs/build.hpp"
#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/jobs/mpi.hpp"
#include "tailsweep/jobs/progress.hpp"
#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/file_info.hpp"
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

/// Consecutive pitch rows of one design whose corridor ends one task
/// refines in order (sharing the probes' trim curves).
constexpr std::size_t kCorridorBlock = 32;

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

/// The spec with its vehicle resolved to every parameter, so that a resume
/// needs no vehicle file.
std::string resolved_spec(const Spec& spec) {
  nlohmann::ordered_json j = spec.source;
  j["vehicle"] = model::vehicle_to_json(spec.base_vehicle);
  return j.dump();
}

/// The identity of a spec: the hash of its resolved text.
std::string spec_hash(const std::string& spec_resolved) { return fnv1a_128(spec_resolved).hex(); }

/// Where a finished job's result came from.
enum class Source { kComputed, kReloaded, kReused };

/// The bytes of a file (the journal, embedded in the output at finish).
std::vector<unsigned char> file_bytes(const std::string& path) {
  std::vector<unsigned char> bytes(std::filesystem::file_size(path));
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t r = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot read '" + path + "'");
    }
    done += static_cast<std::size_t>(r);
  }
  ::close(fd);
  return bytes;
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
        ids_(job_ids(spec, jobs_)),
        axes_(static_axes(spec)),
        writer_(part, internal::output_designs(spec), axes_, outputs::TransitionAxes{jobs_.cases().size()}),
        journal_(journal),
        tally_(spec, jobs_),
        case_sensitivities_(jobs_.cases().size()),
        case_outputs_(jobs_.cases().size()),
        shard_(options.shard),
        in_shard_(jobs_.size(), 1),
        finished_(jobs_.size(), 0) {
    for (std::size_t d = 0; d < spec.design_count(); ++d) vehicles_.push_back(spec.design_vehicle(d));
    if (shard_.count > 1) {
      const std::vector<std::uint32_t> shard_of = internal::assign_shards(spec, jobs_, shard_.count);
      for (std::size_t j = 0; j < jobs_.size(); ++j) in_shard_[j] = shard_of[j] == shard_.index;
    }
    shard_jobs_ = static_cast<std::size_t>(std::count(in_shard_.begin(), in_shard_.end(), 1));
    outputs::JobIds ids;
    for (std::size_t k = 0; k < jobs_.columns().size(); ++k) ids.columns.push_back(ids_[jobs_.column_job(k)].hex());
    for (std::size_t c = 0; c < jobs_.cases().size(); ++c) ids.cases.push_back(ids_[jobs_.case_job(c)].hex());
    writer_.set_job_ids(std::move(ids));
    if (options.progress) start_progress(options, threads);
  }

  /// Jobs this run computes (its shard's).
  std::size_t shard_jobs() const { return shard_jobs_; }

  /// Copies every unfinished job of the shard found in `pool` by identity
  /// (journalled, as if computed now), seed groups only whole; returns how many.
  std::size_t reuse(const internal::ReusePool& pool) {
    std::size_t n = 0;
    for (const std::vector<std::size_t>& members : jobs_.groups()) {
      std::vector<const outputs::TransitionCase*> found;
      for (std::size_t c : members) {
        const std::size_t j = jobs_.case_job(c);
        if (finished_[j] || !in_shard_[j]) break;
        found.push_back(pool.transition(ids_[j]));
        if (!found.back()) break;
      }
      if (found.size() < members.size() || !found.back()) continue;
      for (std::size_t i = 0; i < members.size(); ++i) {
        outputs::TransitionCase c = *found[i];
        c.design = jobs_.cases()[members[i]].design;  // the same inputs, maybe another place in the sweep
        // Another run's sensitivities may be of other parameters (or none).
        c.sensitivity = spec_.sensitivity_parameters.empty()
                            ? engine::TransitionSensitivity{}
                            : internal::case_sensitivity(spec_, vehicles_[c.design],
                                                         jobs_.cases()[members[i]].transition, c.result);
        record_case(members[i], c, Source::kReused, 0);
        finished_[jobs_.case_job(members[i])] = 1;
      }
      n += members.size();
    }
    for (std::size_t k = 0; k < jobs_.columns().size(); ++k) {
      const std::size_t j = jobs_.column_job(k);
      if (finished_[j] || !in_shard_[j]) continue;
      const JournalColumn* found = pool.column(ids_[j]);
      if (!found) continue;
      record_column(k, found->points, found->message, Source::kReused, 0);
      finished_[j] = 1;
      ++n;
    }
    done_ += n;
    reused_ = n;
    return n;
  }

  /// Records the jobs of a journal; returns how many. A record must fit
  /// the spec (its job in range and of its kind, its case of that job's
  /// design, its column of the grid's pitch count); the others are dropped
  /// with a notice on `notices`.
  std::size_t reload(JournalContents& preloaded, std::ostream& notices) {
    std::size_t n = 0, misfits = 0;
    const auto fits = [&](std::uint64_t job, JobKind kind) {
      const auto id = preloaded.ids.find(job);
      return job < jobs_.size() && jobs_[job].kind == kind && in_shard_[job] && !finished_[job] &&
             id != preloaded.ids.end() && id->second == ids_[job];
    };
    // A seed group is reloaded whole or not at all (a run stopped while
    // journalling its cases): its cases depend on each other.
    std::vector<char> fit(jobs_.cases().size(), 0);
    for (auto& [job, c] : preloaded.transitions)
      if (fits(job, JobKind::kTransition) && c.design == jobs_.cases()[jobs_[job].index].design) fit[jobs_[job].index] = 1;
      else ++misfits;
    std::size_t partial = 0;
    for (const std::vector<std::size_t>& members : jobs_.groups()) {
      const bool whole = std::all_of(members.begin(), members.end(), [&](std::size_t c) { return fit[c] != 0; });
      for (std::size_t c : members) {
        if (!fit[c]) continue;
        if (!whole) {
          ++partial;
          continue;
        }
        const std::size_t j = jobs_.case_job(c);
        record_case(c, preloaded.transitions.at(j), Source::kReloaded, 0);
        finished_[j] = 1;
        ++n;
      }
    }
    if (partial > 0)
      notices << "tailsweep: " << partial << " journal record(s) of seed groups the run left unfinished: dropped, "
              << "their groups run again whole\n";
    for (auto& [job, column] : preloaded.columns)
      if (fits(job, JobKind::kStaticColumn) && column.points.size() == spec_.pitch_rad.size()) {
        record_column(jobs_[job].index, std::move(column.points), std::move(column.message), Source::kReloaded, 0);
        finished_[job] = 1;
        ++n;
      } else {
        ++misfits;
      }
    if (misfits > 0)
      notices << "tailsweep: " << misfits << " journal record(s) do not fit the spec (job, identity, design or "
              << "size out of range): dropped, their jobs run again\n";
    done_ = n;
    return n;
  }

  /// Runs the jobs not finished on `threads` threads, until done or
  /// `stop`; returns whether every job finished.
  bool run(int threads, const std::atomic<bool>* stop, bool compute = true) {
    if (mpi_ranks() > 1 && compute) {
      run_distributed(threads, stop);
      compute = false;
    }
    if (!compute) {
      progress_.reset();
      journal_.sync();
      return done_.load() == shard_jobs_;
    }
    tbb::task_arena arena(threads);
    // Self-scheduling in job order: every worker task takes the next job, so
    // the long transition jobs (first in the order) start first and the short
    // static columns fill in behind them (longest-first balancing).
    std::atomic<std::size_t> next{0};
    internal::TaskEdges edges;
    arena.execute([&] {
      tbb::task_group workers;
      for (int t = 0; t < threads; ++t)
        workers.run(edges.body([&] {
          for (std::size_t j = next++; j < jobs_.size(); j = next++) {
            if (stop && stop->load()) return;
            if (finished_[j] || !in_shard_[j] || !jobs_.scheduled(j)) continue;
            run_job(j);
          }
        }));
      workers.wait();
    });
    edges.joined();
    progress_.reset();
    journal_.sync();
    return done_.load() == shard_jobs_;
  }

  /// Envelopes and comparisons (of a complete run), provenance; closes the file.
  RunSummary finish(bool shard_complete, const std::string& started, double wall_s, int threads,
                    const std::string& spec_hash) {
    const bool complete = shard_complete && shard_.count == 1;  // a shard's file is one part of the sweep
    const bool grid = !jobs_.columns().empty();
    // The corridor: every pitch row's trimmable intervals, ends solved exactly (rows in parallel).
    std::vector<std::vector<std::vector<engine::AirspeedInterval>>> rows;
    const bool sensitivities = !spec_.sensitivity_parameters.empty() && complete;
    internal::CorridorEnds ends;
    if (grid && complete) {
      rows = corridor_rows(threads, sensitivities ? &ends : nullptr);
      for (std::size_t d = 0; d < spec_.design_count(); ++d)  // a grid cut short by time_limit has none
        if (!tally_.cut_short(d)) writer_.submit_envelope(d, engine::make_envelope(axes_.pitch_deg, rows[d]));
    }
    if (sensitivities) {
      outputs::Sensitivities out = internal::sweep_sensitivities(spec_, vehicles_, ends, case_sensitivities_, threads);
      if (spec_.sensitivity_grid && grid) {
        std::vector<const std::vector<std::uint8_t>*> trimmed;
        std::vector<const std::vector<engine::TrimVariables>*> roots;
        for (std::size_t d = 0; d < spec_.design_count(); ++d) {
          trimmed.push_back(&tally_.trimmed(d));
          roots.push_back(&tally_.roots(d));
        }
        internal::add_grid_sensitivities(spec_, vehicles_, trimmed, roots, threads, out);
      }
      if (spec_.designs.saltelli_rows > 0) {
        std::vector<char> cut_short(spec_.design_count());
        for (std::size_t d = 0; d < cut_short.size(); ++d) cut_short[d] = grid && tally_.cut_short(d);
        internal::add_sobol_indices(spec_, internal::sobol_outputs(spec_, rows, cut_short, case_outputs_), out);
      }
      writer_.submit_sensitivities(std::move(out));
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
    summary.jobs_in_shard = shard_jobs_;
    summary.jobs_reused = reused_;
    summary.complete = shard_complete;
    summary.point_counts = tally_.point_counts();
    summary.case_counts = tally_.case_counts();
    summary.wall_s = wall_s;
    outputs::RunInfo info = internal::run_info(spec_, tally_, started, wall_s, threads, complete);
    info.spec_hash = spec_hash;
    info.result_version = engine::kResultVersion;
    if (shard_.count > 1) info.shard = std::to_string(shard_.index + 1) + "/" + std::to_string(shard_.count);
    info.jobs_reused = static_cast<std::int64_t>(reused_);
    info.ranks = mpi_ranks();
    journal_.sync();
    info.job_records = file_bytes(journal_.path());
    writer_.finish(info);
    return summary;
  }

 private:
  /// run() over MPI ranks: the unfinished jobs of the shard, longest first,
  /// computed here and on the other ranks; every result recorded here.
  void run_distributed(int threads, const std::atomic<bool>* stop) {
    std::vector<std::size_t> order;
    for (std::size_t j : internal::longest_first(spec_, jobs_))
      if (!finished_[j] && in_shard_[j]) order.push_back(j);
    const auto compute_local = [&](std::size_t j) { run_job(j); };
    const auto receive = [&](std::size_t j, bool transition, std::string_view payload) {
      const JobKind kind = transition ? JobKind::kTransition : JobKind::kStaticColumn;
      if (j >= jobs_.size() || jobs_[j].kind != kind || finished_[j] || !in_shard_[j])
        throw std::runtime_error("MPI: a rank sent a result for job " + std::to_string(j) + ", which it was not given");
      JobId id;
      if (transition) {
        outputs::TransitionCase c;
        decode_transition_record(payload, id, c);
        if (id != ids_[j]) throw std::runtime_error("MPI: a rank computed job " + std::to_string(j) + " of another spec");
        record_case(jobs_[j].index, c, Source::kComputed, c.result.wall_s);
      } else {
        JournalColumn c;
        decode_column_record(payload, id, c);
        if (id != ids_[j] || c.points.size() != spec_.pitch_rad.size())
          throw std::runtime_error("MPI: a rank computed job " + std::to_string(j) + " of another spec");
        record_column(jobs_[j].index, std::move(c.points), std::move(c.message), Source::kComputed, 0);
      }
      finished_[j] = 1;
      done_.fetch_add(1, std::memory_order_relaxed);
    };
    internal::distribute_jobs(spec_.source.dump(), resolved_spec(spec_), order, threads, compute_local, receive, stop);
  }

  /// The trimmable intervals of every design's pitch rows ([design][pitch])
  /// from the tally's classified grid and trims, refined to exact ends in
  /// parallel on `threads` workers. Airspeeds in increasing order. With
  /// `ends`, also each interval's end points ([design][pitch][interval]).
  std::vector<std::vector<std::vector<engine::AirspeedInterval>>> corridor_rows(int threads,
                                                                               internal::CorridorEnds* ends) const {
    const std::size_t n_air = spec_.airspeed_mps.size();
    const std::size_t n_pitch = spec_.pitch_rad.size();
    const std::size_t n_design = spec_.design_count();
    const bool ascending = n_air < 2 || spec_.airspeed_mps[1] > spec_.airspeed_mps[0];
    std::vector<double> airspeed(spec_.airspeed_mps);
    if (!ascending) std::reverse(airspeed.begin(), airspeed.end());
    std::vector<std::vector<std::vector<engine::AirspeedInterval>>> rows(
        n_design, std::vector<std::vector<engine::AirspeedInterval>>(n_pitch));
    if (ends) ends->assign(n_design, std::vector<std::vector<engine::IntervalEndPoints>>(n_pitch));
    // A task works through a fixed block of consecutive rows of one design,
    // in order, its probes sharing their curves (engine::ProbeCurves): the
    // results depend on the blocks, never on the threads.
    const std::size_t n_block = (n_pitch + kCorridorBlock - 1) / kCorridorBlock;
    tbb::task_arena arena(threads);
    internal::TaskEdges edges;
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, n_design * n_block, edges.body([&](std::size_t job) {
        const std::size_t d = job / n_block, first = job % n_block * kCorridorBlock;
        const auto& trimmed = tally_.trimmed(d);
        const auto& roots = tally_.roots(d);
        engine::ProbeCurves probes;
        for (std::size_t p = first; p < std::min(first + kCorridorBlock, n_pitch); ++p) {
          std::vector<std::uint8_t> row(trimmed.begin() + p * n_air, trimmed.begin() + (p + 1) * n_air);
          std::vector<engine::TrimVariables> row_roots(roots.begin() + p * n_air, roots.begin() + (p + 1) * n_air);
          if (!ascending) {
            std::reverse(row.begin(), row.end());
            std::reverse(row_roots.begin(), row_roots.end());
          }
          rows[d][p] = engine::row_intervals(vehicles_[d], spec_.trim, spec_.pitch_rad[p], airspeed, row, row_roots,
                                             ends ? &(*ends)[d][p] : nullptr, &probes);
        }
      }));
    });
    edges.joined();
    return rows;
  }

  void start_progress(const RunOptions& options, int threads) {
    std::ostream& err = options.progress_stream ? *options.progress_stream : std::cerr;
    const bool tty = options.progress_stream == nullptr && is_terminal(2);
    std::size_t n_cases = 0, n_columns = 0;
    for (std::size_t j = 0; j < jobs_.size(); ++j)
      if (in_shard_[j]) ++(jobs_[j].kind == JobKind::kTransition ? n_cases : n_columns);
    // Static-only sweeps count trim points, mixed ones jobs of each kind
    // (the ETA weights each kind by its measured cost).
    std::vector<ProgressKind> kinds;
    if (n_cases) kinds.push_back({"transitions", n_cases});
    if (n_columns)
      kinds.push_back({n_cases ? "static" : "points", n_cases ? n_columns : n_columns * spec_.pitch_rad.size()});
    progress_.emplace(err, n_cases ? "jobs" : "points", std::move(kinds), threads, tty,
                      std::chrono::milliseconds(tty ? 200 : 5000));
  }

  void record_case(std::size_t c, const outputs::TransitionCase& out, Source source, double busy_s) {
    tally_.record_case(c, out);
    if (out.result.status == engine::TransitionStatus::kConverged)
      case_outputs_[c] = {out.result.final_time, out.result.dh_max_loss};
    case_sensitivities_[c] = out.sensitivity;  // computed with the case, journalled with it
    const std::size_t j = jobs_.case_job(c);
    if (source != Source::kReloaded) journal_.append_transition(j, ids_[j], out);
    writer_.submit_transition(c, out);
    if (progress_) {
      if (source == Source::kComputed) progress_->add(0, 1, busy_s);
      else if (source == Source::kReused) progress_->add_reused(0, 1);
      else progress_->add_reloaded(0, 1);
      if (out.result.status != engine::TransitionStatus::kConverged) progress_->add_failed(1);
    }
  }

  void record_column(std::size_t k, std::vector<engine::TrimPoint> column, std::string message, Source source,
                     double busy_s) {
    const std::size_t j = jobs_.column_job(k);
    if (source != Source::kReloaded) journal_.append_column(j, ids_[j], column, message);
    const std::int64_t errors = tally_.record_column(k, column, std::move(message));
    const ColumnRow row = jobs_.columns()[k];
    writer_.submit_static_column(row.design, row.airspeed, std::move(column));
    if (progress_) {
      const std::size_t kind = jobs_.cases().empty() ? 0 : 1;
      const std::uint64_t units = jobs_.cases().empty() ? spec_.pitch_rad.size() : 1;
      if (source == Source::kComputed) progress_->add(kind, units, busy_s);
      else if (source == Source::kReused) progress_->add_reused(kind, units);
      else progress_->add_reloaded(kind, units);
      if (errors > 0) progress_->add_failed(static_cast<std::uint64_t>(errors));
    }
  }

  /// Scheduled job j: a column, or the seed group of its first case, every case recorded.
  void run_job(std::size_t j) {
    const Job job = jobs_[j];
    if (job.kind == JobKind::kStaticColumn) {
      run_column(job.index);
      done_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    const auto t_job = std::chrono::steady_clock::now();
    const std::size_t g = jobs_.group_of(job.index);
    const std::vector<outputs::TransitionCase> out = internal::compute_group(spec_, jobs_, vehicles_, g);
    const std::vector<std::size_t>& members = jobs_.groups()[g];
    const double busy_s = seconds_since(t_job) / static_cast<double>(members.size());
    for (std::size_t i = 0; i < members.size(); ++i) record_case(members[i], out[i], Source::kComputed, busy_s);
    done_.fetch_add(members.size(), std::memory_order_relaxed);
  }

  void run_column(std::size_t k) {
    const auto t_job = std::chrono::steady_clock::now();
    JournalColumn column = internal::compute_column(spec_, jobs_, vehicles_, k);
    record_column(k, std::move(column.points), std::move(column.message), Source::kComputed, seconds_since(t_job));
  }

  const Spec& spec_;
  const JobList jobs_;
  const std::vector<JobId> ids_;  // by job
  const outputs::StaticAxes axes_;
  outputs::SweepWriter writer_;
  Journal& journal_;
  Tally tally_;
  std::vector<model::Vehicle> vehicles_;
  /// Each case's design sensitivities (when the spec asks), written by the
  /// job owning the case only.
  std::vector<engine::TransitionSensitivity> case_sensitivities_;
  /// Each converged case's t_f and altitude loss (Sobol indices), likewise.
  std::vector<internal::CaseOutputs> case_outputs_;
  std::optional<Progress> progress_;
  const Shard shard_;
  std::vector<char> in_shard_;  // by job: computed by this run
  std::size_t shard_jobs_ = 0;
  std::vector<char> finished_;  // by job: reloaded from the journal
  std::atomic<std::size_t> done_{0};
  std::size_t reused_ = 0;
};

/// Runs every job of `spec` not in `preloaded` (which a resume reloaded from
/// the journal), journals each finished one, writes the file.
RunSummary execute(const Spec& spec, const std::string& out_path, const RunOptions& options,
                   JournalContents preloaded, Journal& journal, const std::string& hash,
                   const internal::ReusePool* pool = nullptr, bool compute = true) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string started = internal::iso_utc_now();
  const std::string part = out_path + ".part";
  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  Execution execution(spec, part, options, threads, journal);
  const std::size_t reloaded =
      execution.reload(preloaded, options.notice_stream ? *options.notice_stream : std::cerr);
  if (pool) execution.reuse(*pool);
  const bool complete = execution.run(threads, options.stop, compute);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunSummary summary = execution.finish(complete, started, wall_s, threads, hash);
  summary.jobs_reloaded = reloaded;
  if (pool) summary.jobs_skipped = pool->skipped();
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

namespace {

/// Refuses to replace an existing output or the journal of an interrupted
/// run unless options.overwrite (then says what it discards).
void refuse_existing(const std::string& out_path, const RunOptions& options) {
  if (std::filesystem::exists(out_path) && !options.overwrite)
    throw std::invalid_argument("output '" + out_path + "' exists; pass --overwrite to replace it");
  const std::string jpath = journal_path(out_path);
  if (!std::filesystem::exists(jpath)) return;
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

/// A new run of `spec` (as written: `source`; resolved: `resolved`) into
/// the locked, checked `out_path`; the journal removed when complete.
RunSummary run_new(const Spec& spec, const std::string& source, const std::string& resolved,
                   const std::string& out_path, const RunOptions& options, const internal::ReusePool* pool,
                   bool compute) {
  RunSummary s;
  {
    Journal journal(journal_path(out_path), source, resolved, options.shard);
    s = naming_the_file(out_path, [&] {
      return execute(spec, out_path, options, {}, journal, spec_hash(resolved), pool, compute);
    });
  }
  if (s.complete) std::filesystem::remove(journal_path(out_path));
  return s;
}

std::optional<internal::ReusePool> reuse_pool(const std::vector<std::string>& files, std::ostream& notices) {
  if (files.empty()) return std::nullopt;
  std::vector<internal::FileJobs> jobs;
  for (const std::string& f : files) jobs.push_back(internal::read_file_jobs(f));
  return std::optional<internal::ReusePool>(std::in_place, std::move(jobs), notices);
}

}  // namespace

RunSummary run_sweep(const Spec& spec, const std::string& out_path, const RunOptions& options) {
  check_output_path(out_path, options.create_directory);
  if (options.shard.count == 0 || options.shard.index >= options.shard.count)
    throw std::invalid_argument("shard " + std::to_string(options.shard.index + 1) + "/" +
                                std::to_string(options.shard.count) + ": K/N needs 1 <= K <= N");
  const internal::OutputLock lock(out_path);
  refuse_existing(out_path, options);
  std::ostream& notices = options.notice_stream ? *options.notice_stream : std::cerr;
  const std::optional<internal::ReusePool> pool = reuse_pool(options.reuse, notices);
  return run_new(spec, spec.source.dump(), resolved_spec(spec), out_path, options, pool ? &*pool : nullptr, true);
}

ReuseCount count_reusable(const Spec& spec, const std::vector<std::string>& files, std::ostream& notices) {
  const std::optional<internal::ReusePool> pool = reuse_pool(files, notices);
  const JobList jobs(spec);
  ReuseCount out;
  out.jobs = jobs.size();
  if (!pool) return out;
  out.skipped = pool->skipped();
  const std::vector<JobId> ids = job_ids(spec, jobs);
  for (const std::vector<std::size_t>& members : jobs.groups())  // seed groups only whole
    if (std::all_of(members.begin(), members.end(),
                    [&](std::size_t c) { return pool->transition(ids[jobs.case_job(c)]) != nullptr; }))
      out.reusable += members.size();
  for (std::size_t k = 0; k < jobs.columns().size(); ++k)
    if (pool->column(ids[jobs.column_job(k)]) != nullptr) ++out.reusable;
  return out;
}

RunSummary merge_sweeps(const std::vector<std::string>& parts, const std::string& out_path,
                        const MergeOptions& options) {
  if (parts.empty()) throw std::invalid_argument("merge: no part files given");
  check_output_path(out_path, false);
  // Every part: of one spec, one result version, one shard count, each shard once.
  std::vector<internal::FileJobs> files;
  std::map<std::uint32_t, std::string> shard_files;
  for (const std::string& part : parts) {
    internal::FileJobs f = internal::read_file_jobs(part);
    const JournalContents& c = f.contents;
    const internal::FileJobs* first = files.empty() ? &f : &files.front();
    if (spec_hash(c.spec_resolved) != spec_hash(first->contents.spec_resolved))
      throw std::invalid_argument("merge: '" + part + "' holds a shard of another spec than '" + first->path +
                                  "' (spec_hash differs)");
    if (c.result_version != engine::kResultVersion)
      throw std::invalid_argument("merge: '" + part + "' was computed by engine result version " +
                                  std::to_string(c.result_version) + ", this build computes version " +
                                  std::to_string(engine::kResultVersion) + ": rerun that shard");
    if (c.shard.count != first->contents.shard.count)
      throw std::invalid_argument("merge: '" + part + "' is shard " + std::to_string(c.shard.index + 1) + "/" +
                                  std::to_string(c.shard.count) + ", '" + first->path + "' one of " +
                                  std::to_string(first->contents.shard.count));
    if (const auto [it, fresh] = shard_files.emplace(c.shard.index, part); !fresh)
      throw std::invalid_argument("merge: shard " + std::to_string(c.shard.index + 1) + "/" +
                                  std::to_string(c.shard.count) + " given twice: '" + it->second + "' and '" +
                                  part + "'");
    files.push_back(std::move(f));
  }
  const JournalContents& head = files.front().contents;
  Spec spec = parse_spec(nlohmann::ordered_json::parse(head.spec_resolved), SpecOptions{.allow_large = true});
  spec.source = nlohmann::ordered_json::parse(head.spec_source);
  const std::string source = head.spec_source, resolved = head.spec_resolved;
  // Missing shards, unfinished parts.
  std::vector<std::string> gaps;
  for (std::uint32_t k = 0; k < head.shard.count; ++k)
    if (!shard_files.count(k))
      gaps.push_back("shard " + std::to_string(k + 1) + "/" + std::to_string(head.shard.count) +
                     " is missing (none of the parts holds it)");
  {
    const JobList jobs(spec);
    const std::vector<std::uint32_t> shard_of = internal::assign_shards(spec, jobs, head.shard.count);
    for (const internal::FileJobs& f : files) {
      const std::size_t want =
          static_cast<std::size_t>(std::count(shard_of.begin(), shard_of.end(), f.contents.shard.index));
      if (f.contents.ids.size() < want)
        gaps.push_back("'" + f.path + "' (shard " + std::to_string(f.contents.shard.index + 1) + "/" +
                       std::to_string(head.shard.count) + ") holds " + std::to_string(f.contents.ids.size()) +
                       " of its " + std::to_string(want) + " jobs: finish it with tailsweep resume");
    }
  }
  if (!gaps.empty() && !options.allow_partial)
    throw std::invalid_argument("merge: " + gaps.front() + (gaps.size() > 1 ? " (and " + std::to_string(gaps.size() - 1) +
                                " more)" : "") + "; pass --allow-partial to write what there is");
  std::ostream& notices = options.run.notice_stream ? *options.run.notice_stream : std::cerr;
  for (const std::string& g : gaps) notices << "tailsweep: merge --allow-partial: " << g << "\n";
  const internal::OutputLock lock(out_path);
  refuse_existing(out_path, options.run);
  const internal::ReusePool pool(std::move(files), notices);
  RunOptions o = options.run;
  o.shard = {};
  return run_new(spec, source, resolved, out_path, o, &pool, false);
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
  // Nothing stale is ever mixed in: results of another engine result
  // version may differ from what this build computes.
  if (contents.result_version != engine::kResultVersion)
    throw std::invalid_argument("'" + jpath + "' was written by engine result version " +
                                std::to_string(contents.result_version) + ", this build computes version " +
                                std::to_string(engine::kResultVersion) +
                                " (its results may differ), so tailsweep resume cannot continue it: run the spec "
                                "again (tailsweep run SPEC -o " + out_path + " --overwrite)");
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
  RunOptions o = options;
  o.shard = contents.shard;  // a shard's run resumes as that shard
  const std::string hash = spec_hash(contents.spec_resolved);
  RunSummary s;
  {
    Journal journal(jpath);  // appends after the last intact record
    s = naming_the_file(out_path, [&] { return execute(spec, out_path, o, std::move(contents), journal, hash); });
  }
  if (s.complete) std::filesystem::remove(jpath);
  return s;
}

}  // namespace tailsweep::jobs
