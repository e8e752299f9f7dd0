// The /trajectories group (trajectories.hpp), written from the table of
// trajectory_records.hpp: encoding and the in-order, chunk-wise appending.
#include "trajectories.hpp"

#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "tailsweep/model/units.hpp"
#include "trajectory_records.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {
namespace {

/// Trajectories are appended to /trajectories in whole chunks of this many
/// samples (64 KiB of doubles); the remainder of the last one at finish().
constexpr hsize_t kObsChunk = 8192;

namespace r = trajectory_records;
using r::kSamples;

static_assert(kTrajectoryColumns == kSamples.size());

/// Grows the 1-D dataset `dataset` of extent `size` by `values`.
template <Numeric T>
void append(hid_t dataset, hsize_t size, std::span<const T> values) {
  const hsize_t grown = size + values.size();
  extend_dataset(dataset, {&grown, 1});
  const hsize_t extent = values.size();
  write_hyperslab<T>(dataset, {&size, 1}, {&extent, 1}, values);
}

}  // namespace

std::size_t sample_count(const engine::Trajectory& t, std::size_t case_index) {
  const std::size_t n = t.time.size();
  for (std::size_t size : {t.state.size(), t.thrust_cmd.size(), t.elevon_cmd.size(), t.thrust.size(),
                           t.elevon.size(), t.thrust_limit.size(), t.alpha_in.size(),
                           t.alpha_out.size(), t.airspeed.size()}) {
    if (size != n) {
      throw std::invalid_argument("submit_transition(case " + std::to_string(case_index) +
                                  "): the trajectory's arrays must all have time.size() = " +
                                  std::to_string(n) + " elements, one has " + std::to_string(size));
    }
  }
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("submit_transition(case " + std::to_string(case_index) +
                                "): more than 2^31-1 samples");
  }
  return n;
}

EncodedTrajectory encode_trajectory(std::size_t case_index, const engine::Trajectory& t) {
  EncodedTrajectory encoded{case_index, {}};
  for (std::size_t k = 0; k < kSamples.size(); ++k) {
    std::vector<double>& column = encoded.columns[k];
    column.resize(t.time.size());
    for (std::size_t i = 0; i < column.size(); ++i) column[i] = kSamples[k].value({t, i});
  }
  return encoded;
}

TrajectoriesGroup::TrajectoriesGroup(hid_t file, std::size_t n_cases) {
  group_ = create_group(file, "trajectories");
  const hid_t group = group_.id();
  set_attribute(group, "featureType", "trajectory");
  case_ = create_coordinate<std::int32_t>(group, r::kCase, indices(n_cases));
  DatasetOptions appended;  // extent 0, unlimited, grown a whole chunk at a time
  appended.chunk_dims = {kObsChunk};
  obs_ = create_coordinate<std::int64_t>(group, r::kObs, {}, appended);
  row_size_ = create_variable<std::int32_t>(group, r::kRowSize, {case_.id()});
  row_start_ = create_variable<std::int64_t>(group, r::kRowStart, {case_.id()});
  for (std::size_t k = 0; k < kSamples.size(); ++k)
    variables_[k] = create_variable<double>(group, kSamples[k], {obs_.id()}, appended);
}

void TrajectoriesGroup::receive(EncodedTrajectory trajectory) {
  if (trajectory.case_index != next_case_) {
    waiting_.emplace(trajectory.case_index, std::move(trajectory));
    return;
  }
  stage(trajectory);
  for (auto next = waiting_.begin(); next != waiting_.end() && next->first == next_case_;
       next = waiting_.erase(next)) {
    stage(next->second);
  }
  append_staged(false);
}

void TrajectoriesGroup::stage(EncodedTrajectory& trajectory) {
  for (std::size_t k = 0; k < staged_.size(); ++k) {
    staged_[k].insert(staged_[k].end(), trajectory.columns[k].begin(), trajectory.columns[k].end());
  }
  next_case_ = trajectory.case_index + 1;
}

void TrajectoriesGroup::append_staged(bool all) {
  const hsize_t staged = staged_[0].size();
  const hsize_t count = all ? staged : staged / kObsChunk * kObsChunk;
  if (count == 0) return;
  std::vector<std::int64_t> obs(count);
  std::iota(obs.begin(), obs.end(), static_cast<std::int64_t>(obs_written_));
  append<std::int64_t>(obs_.id(), obs_written_, obs);
  for (std::size_t k = 0; k < staged_.size(); ++k) {
    std::vector<double>& column = staged_[k];
    append<double>(variables_[k].id(), obs_written_, std::span(column).first(count));
    column.erase(column.begin(), column.begin() + static_cast<std::ptrdiff_t>(count));
  }
  obs_written_ += count;
}

void TrajectoriesGroup::finish(std::span<const std::int32_t> row_sizes) {
  // The cases that never arrived have no samples: the waiting ones follow.
  for (auto& [index, trajectory] : waiting_) stage(trajectory);
  waiting_.clear();
  append_staged(true);
  std::vector<std::int64_t> row_start(row_sizes.size());
  std::exclusive_scan(row_sizes.begin(), row_sizes.end(), row_start.begin(), std::int64_t{0});
  write_dataset<std::int32_t>(row_size_.id(), row_sizes);
  write_dataset<std::int64_t>(row_start_.id(), row_start);
}

}  // namespace tailsweep::outputs::internal
