// The /trajectories group of the sweep file (private to the outputs layer):
// every case's trajectory as a CF contiguous ragged slice of the [obs]
// variables, encoded into file units on the workers and appended by the
// writer thread in case order, a whole chunk of samples at a time.
#pragma once

#include <hdf5.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "tailsweep/engine/transition.hpp"
#include "tailsweep/outputs/h5.hpp"

namespace tailsweep::outputs::internal {

/// Number of [obs] variables of /trajectories.
constexpr std::size_t kTrajectoryColumns = 16;

/// The trajectory of one case in file units, one array per [obs] variable.
struct EncodedTrajectory {
  std::size_t case_index;
  std::array<std::vector<double>, kTrajectoryColumns> columns;
};

/// Number of samples of `t`; throws std::invalid_argument (naming
/// submit_transition and `case_index`) unless every array of `t` has one
/// element per sample and there are fewer than 2^31.
std::size_t sample_count(const engine::Trajectory& t, std::size_t case_index);

/// The [obs] columns of `t` in file units (angles in degree).
EncodedTrajectory encode_trajectory(std::size_t case_index, const engine::Trajectory& t);

/// The /trajectories group while the file is written.
class TrajectoriesGroup {
 public:
  /// Creates /trajectories under `file` for `n_cases` cases: the case and
  /// obs coordinates, row_size, row_start and the [obs] variables, extent 0.
  TrajectoriesGroup(hid_t file, std::size_t n_cases);

  /// Writer side: stages the trajectory if every earlier case has arrived
  /// (with those of later cases waiting for it), else keeps it waiting;
  /// appends the whole chunks staged.
  void receive(EncodedTrajectory trajectory);
  /// After the writer stopped: appends every waiting trajectory in case
  /// order (cases never submitted have no samples) and writes row_size
  /// (`row_sizes`, samples per case) and row_start.
  void finish(std::span<const std::int32_t> row_sizes);

 private:
  /// Moves a trajectory to the end of the staged samples.
  void stage(EncodedTrajectory& trajectory);
  /// Appends the staged samples: whole chunks, or all of them when `all`
  /// (the remainder at the end).
  void append_staged(bool all);

  Handle group_;
  Handle case_;       // the case coordinate
  Handle row_size_;
  Handle row_start_;
  Handle obs_;        // the obs coordinate, extended with the variables
  std::array<Handle, kTrajectoryColumns> variables_;
  std::size_t next_case_ = 0;                          // first case not yet staged
  std::map<std::size_t, EncodedTrajectory> waiting_;   // arrived before an earlier case
  std::array<std::vector<double>, kTrajectoryColumns> staged_;
  hsize_t obs_written_ = 0;
};

}  // namespace tailsweep::outputs::internal
