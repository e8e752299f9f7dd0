// SweepWriter (tailsweep/outputs/sweep_file.hpp): the constructor lays out
// /provenance, /designs, /static and, with transition cases, /transitions
// and /trajectories (docs/hdf5-layout.md); a writer thread owns the file
// while workers submit static trim columns and transition cases (whose
// trajectories it appends in case order); finish() writes the envelopes,
// the /transitions rows, /messages, the provenance and the root attributes
// and closes the file. The groups themselves live in designs.cpp,
// static_group.cpp, trajectories.cpp, transition_groups.cpp and
// provenance.cpp; this file holds the queue, the thread and their wiring.
#include "tailsweep/outputs/sweep_file.hpp"

#include <tbb/concurrent_queue.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include "comparison_group.hpp"
#include "sensitivity_group.hpp"
#include "designs.hpp"
#include "provenance.hpp"
#include "static_group.hpp"
#include "tailsweep/outputs/h5.hpp"
#include "trajectories.hpp"
#include "transition_groups.hpp"

namespace tailsweep::outputs {

using internal::Column;
using internal::EncodedBlock;
using internal::EncodedTrajectory;
using internal::encode_trajectory;
using internal::sample_count;

struct SweepWriter::Impl {
  Impl(const std::string& path, const DesignTable& designs, const StaticAxes& axes,
       const TransitionAxes& transitions, std::size_t queue_capacity);

  /// Body of the writer thread: writes blocks and trajectories until the
  /// stop signal.
  void run();
  /// Worker side: files the column into its block and queues the block for
  /// the writer once complete (encoded on the calling thread).
  void add_column(Column column);
  /// After the writer stopped: appends every waiting trajectory, writes
  /// row_size, row_start, /messages and the /transitions rows.
  void write_transition_groups();

  /// Throws the first error of the writer thread, if any; and logic_error
  /// once finish() has begun.
  void check_accepting(const char* caller);
  void stop_writer() noexcept;
  /// Closes every object but the file.
  void close_objects() noexcept;
  /// Best effort after a failure: marks the file partial and closes it.
  void abandon() noexcept;

  std::size_t n_designs_ = 0;
  std::size_t n_pitch_ = 0;
  std::size_t n_airspeed_ = 0;
  std::size_t n_cases_ = 0;

  Handle file_;
  Handle provenance_;   // created empty so that groups are in layout order
  std::optional<internal::StaticGroup> static_;              // when the sweep has a static grid
  Handle transitions_;  // /transitions, filled at finish()
  std::optional<internal::TrajectoriesGroup> trajectories_;  // when it has transition cases

  tbb::concurrent_bounded_queue<std::optional<std::variant<EncodedBlock, EncodedTrajectory>>>
      queue_;  // nullopt: stop
  std::mutex mutex_;  // guards error_, envelopes_, cases_, comparisons_, sensitivities_, row_sizes_
  std::exception_ptr error_;
  std::vector<std::optional<engine::Envelope>> envelopes_;
  std::vector<std::optional<engine::Comparison>> comparisons_;  // rows of /comparison
  std::optional<Sensitivities> sensitivities_;                  // /sensitivities, when submitted
  std::vector<std::optional<TransitionCase>> cases_;  // rows of /transitions, trajectories cleared
  std::vector<std::int32_t> row_sizes_;               // samples of each case's trajectory
  JobIds job_ids_;                                    // "" until set_job_ids
  std::atomic<bool> accepting_{true};  // until finish() or the destructor begins
  std::thread writer_;                 // started last: nothing after it may throw
};

SweepWriter::Impl::Impl(const std::string& path, const DesignTable& designs,
                        const StaticAxes& axes, const TransitionAxes& transitions,
                        std::size_t queue_capacity)
    : n_designs_(designs.count),
      n_pitch_(axes.pitch_deg.size()),
      n_airspeed_(axes.airspeed_mps.size()),
      n_cases_(transitions.cases) {
  internal::validate_designs(designs);
  internal::validate_static_axes(axes);
  if (queue_capacity < 1) throw std::invalid_argument("SweepWriter queue_capacity = 0: must be >= 1");
  if (n_cases_ > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("TransitionAxes.cases = " + std::to_string(n_cases_) +
                                ": must be below 2^31");
  }
  queue_.set_capacity(static_cast<std::ptrdiff_t>(queue_capacity));
  envelopes_.resize(n_designs_);
  cases_.resize(n_cases_);
  comparisons_.resize(n_cases_);
  row_sizes_.assign(n_cases_, 0);
  job_ids_.columns.assign(n_designs_ * n_airspeed_, "");
  job_ids_.cases.assign(n_cases_, "");

  file_ = create_file(path);
  provenance_ = create_group(file_.id(), "provenance");
  internal::write_designs(file_.id(), designs);
  if (n_pitch_ > 0 && n_airspeed_ > 0) static_.emplace(file_.id(), n_designs_, axes);
  if (n_cases_ > 0) {
    transitions_ = create_group(file_.id(), "transitions");
    trajectories_.emplace(file_.id(), n_cases_);
  }
  writer_ = std::thread([this] { run(); });
}

void SweepWriter::Impl::run() {
  std::optional<std::variant<EncodedBlock, EncodedTrajectory>> item;
  for (;;) {
    try {
      queue_.pop(item);
    } catch (const tbb::user_abort&) {
      return;  // stop_writer() could not queue the stop signal
    }
    if (!item) return;
    {
      // After an error keep draining, so that no submitter blocks forever.
      const std::lock_guard lock(mutex_);
      if (error_) continue;
    }
    try {
      if (auto* block = std::get_if<EncodedBlock>(&*item)) {
        static_->write_block(*block);
      } else {
        trajectories_->receive(std::get<EncodedTrajectory>(std::move(*item)));
      }
    } catch (...) {
      const std::lock_guard lock(mutex_);
      error_ = std::current_exception();
    }
  }
}

void SweepWriter::Impl::add_column(Column column) {
  if (std::optional<EncodedBlock> block = static_->add_column(std::move(column))) {
    queue_.push(std::move(*block));
  }
}

void SweepWriter::Impl::write_transition_groups() {
  if (!trajectories_) return;  // no transition cases, or closed already
  trajectories_->finish(row_sizes_);
  internal::write_transition_rows(file_.id(), transitions_.id(), cases_, job_ids_.cases);
  if (std::any_of(comparisons_.begin(), comparisons_.end(), [](const auto& c) { return c.has_value(); }))
    internal::write_comparison(file_.id(), comparisons_);
}

void SweepWriter::Impl::check_accepting(const char* caller) {
  if (!accepting_) throw std::logic_error(std::string(caller) + " after finish()");
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void SweepWriter::Impl::stop_writer() noexcept {
  try {
    queue_.push(std::nullopt);
  } catch (...) {
    queue_.abort();  // out of memory: wake the writer, which then ends by exception
  }
  if (writer_.joinable()) writer_.join();
}

void SweepWriter::Impl::close_objects() noexcept {
  trajectories_.reset();
  transitions_ = Handle();
  static_.reset();
  provenance_ = Handle();
}

void SweepWriter::Impl::abandon() noexcept {
  try {
    if (!error_) {  // keep what finished
      if (static_) {
        static_->flush_incomplete_blocks();
        static_->write_job_ids(job_ids_.columns);
      }
      write_transition_groups();
    }
  } catch (...) {
    // Best effort: the file is marked partial below either way.
  }
  close_objects();
  if (!file_) return;
  try {
    set_attribute(file_.id(), "run_status", "partial");
  } catch (...) {
    // The file may be unusable; closing it below is all that is left to do.
  }
  file_ = Handle();
}

SweepWriter::SweepWriter(const std::string& path, const DesignTable& designs,
                         const StaticAxes& axes, std::size_t queue_capacity)
    : SweepWriter(path, designs, axes, TransitionAxes{}, queue_capacity) {}

SweepWriter::SweepWriter(const std::string& path, const DesignTable& designs,
                         const StaticAxes& axes, const TransitionAxes& transitions,
                         std::size_t queue_capacity)
    : impl_(std::make_unique<Impl>(path, designs, axes, transitions, queue_capacity)) {}

SweepWriter::~SweepWriter() {
  if (!impl_->accepting_.exchange(false)) return;  // finish() ran
  impl_->stop_writer();
  impl_->abandon();
}

void SweepWriter::submit_static_column(std::size_t design, std::size_t airspeed_index,
                                       std::vector<engine::TrimPoint> column) {
  if (design >= impl_->n_designs_ || airspeed_index >= impl_->n_airspeed_ ||
      column.size() != impl_->n_pitch_) {
    throw std::invalid_argument("submit_static_column(design " + std::to_string(design) +
                                ", airspeed_index " + std::to_string(airspeed_index) + ", " +
                                std::to_string(column.size()) + " points): the grid has " +
                                std::to_string(impl_->n_designs_) + " designs, " +
                                std::to_string(impl_->n_airspeed_) + " airspeeds, " +
                                std::to_string(impl_->n_pitch_) + " pitches");
  }
  impl_->check_accepting("submit_static_column");
  impl_->add_column(Column{design, airspeed_index, std::move(column)});
}

void SweepWriter::submit_envelope(std::size_t design, engine::Envelope envelope) {
  const std::size_t n_pitch = impl_->n_pitch_;
  const auto total = [](const std::vector<std::int32_t>& counts) {
    return static_cast<std::size_t>(std::accumulate(counts.begin(), counts.end(), std::int64_t{0}));
  };
  if (design >= impl_->n_designs_ || envelope.v_min.size() != n_pitch ||
      envelope.v_max.size() != n_pitch || envelope.intervals.size() != n_pitch ||
      envelope.interval_lo.size() != total(envelope.intervals) ||
      envelope.interval_hi.size() != envelope.interval_lo.size() ||
      envelope.boundary_pitch.size() != envelope.boundary_airspeed.size() ||
      envelope.boundary_pitch.size() != total(envelope.ring_size) ||
      envelope.ring_hole.size() != envelope.ring_size.size()) {
    throw std::invalid_argument("submit_envelope(design " + std::to_string(design) +
                                "): needs design < " + std::to_string(impl_->n_designs_) +
                                ", v_min, v_max, intervals of " + std::to_string(n_pitch) +
                                " rows, interval_lo, interval_hi of sum(intervals) values, and boundary_pitch,"
                                " boundary_airspeed of sum(ring_size) points with one ring_hole flag per ring");
  }
  impl_->check_accepting("submit_envelope");
  const std::lock_guard lock(impl_->mutex_);
  if (impl_->envelopes_[design]) {
    throw std::invalid_argument("submit_envelope: design " + std::to_string(design) +
                                " was already submitted");
  }
  impl_->envelopes_[design] = std::move(envelope);
}

void SweepWriter::submit_transition(std::size_t case_index, const TransitionCase& c) {
  if (case_index >= impl_->n_cases_ || c.design >= impl_->n_designs_) {
    throw std::invalid_argument("submit_transition(case " + std::to_string(case_index) +
                                ", design " + std::to_string(c.design) + "): the file has " +
                                std::to_string(impl_->n_cases_) + " cases, " +
                                std::to_string(impl_->n_designs_) + " designs");
  }
  const std::size_t samples = sample_count(c.result.trajectory, case_index);
  impl_->check_accepting("submit_transition");
  EncodedTrajectory encoded = encode_trajectory(case_index, c.result.trajectory);
  TransitionCase row = c;
  row.result.trajectory = {};  // its samples travel to the writer thread
  {
    const std::lock_guard lock(impl_->mutex_);
    if (impl_->cases_[case_index]) {
      throw std::invalid_argument("submit_transition: case " + std::to_string(case_index) +
                                  " was already submitted");
    }
    impl_->cases_[case_index] = std::move(row);
    impl_->row_sizes_[case_index] = static_cast<std::int32_t>(samples);
  }
  impl_->queue_.push(std::move(encoded));
}

void SweepWriter::submit_comparison(std::size_t case_index, const engine::Comparison& c) {
  if (case_index >= impl_->n_cases_) {
    throw std::invalid_argument("submit_comparison(case " + std::to_string(case_index) + "): the file has " +
                                std::to_string(impl_->n_cases_) + " cases");
  }
  impl_->check_accepting("submit_comparison");
  const std::lock_guard lock(impl_->mutex_);
  impl_->comparisons_[case_index] = c;
}

void SweepWriter::submit_sensitivities(Sensitivities s) {
  internal::validate_sensitivities(s);
  impl_->check_accepting("submit_sensitivities");
  const std::lock_guard lock(impl_->mutex_);
  impl_->sensitivities_ = std::move(s);
}

void SweepWriter::set_job_ids(JobIds ids) {
  if ((impl_->static_ ? ids.columns.size() != impl_->job_ids_.columns.size() : !ids.columns.empty()) ||
      ids.cases.size() != impl_->n_cases_)
    throw std::invalid_argument("set_job_ids: " + std::to_string(ids.columns.size()) + " column and " +
                                std::to_string(ids.cases.size()) + " case identities for " +
                                std::to_string(impl_->job_ids_.columns.size()) + " columns and " +
                                std::to_string(impl_->n_cases_) + " cases");
  impl_->check_accepting("set_job_ids");
  const std::lock_guard lock(impl_->mutex_);
  impl_->job_ids_ = std::move(ids);
}

void SweepWriter::finish(const RunInfo& info) {
  internal::validate_run_info(info);
  if (!impl_->accepting_.exchange(false)) throw std::logic_error("SweepWriter::finish called twice");
  impl_->stop_writer();
  try {
    if (impl_->error_) std::rethrow_exception(impl_->error_);
    if (impl_->static_) {
      impl_->static_->flush_incomplete_blocks();
      impl_->static_->write_envelopes(impl_->envelopes_);
      impl_->static_->write_job_ids(impl_->job_ids_.columns);
    }
    impl_->write_transition_groups();
    if (impl_->sensitivities_) internal::write_sensitivities(impl_->file_.id(), *impl_->sensitivities_);
    internal::write_provenance(impl_->provenance_.id(), info);
    internal::write_root_attributes(impl_->file_.id(), info, impl_->n_cases_ > 0);
    impl_->close_objects();
    impl_->file_.close();
  } catch (...) {
    impl_->abandon();
    throw;
  }
}

}  // namespace tailsweep::outputs
