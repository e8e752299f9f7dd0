// The crash-safe journal of a run (OUT.journal beside OUT.part): the spec,
// then one checksummed record per finished job, appended with write(2) so
// that a killed process loses at most the jobs in flight. `tailsweep
// resume` reloads the finished jobs from it and runs the rest; the HDF5
// file is rebuilt, never trusted after a crash.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::jobs {

/// A finished static job: its column and, if it failed, why.
struct JournalColumn {
  std::vector<engine::TrimPoint> points;
  std::string message;
};

/// What a journal holds.
struct JournalContents {
  std::string spec_source;    ///< the spec as written (JSON)
  std::string spec_resolved;  ///< the spec with the vehicle resolved to its parameters (JSON)
  std::map<std::uint64_t, JournalColumn> columns;                      ///< by job index
  std::map<std::uint64_t, outputs::TransitionCase> transitions;        ///< by job index
  std::uint64_t discarded_bytes = 0;  ///< a torn or corrupt tail, dropped
};

/// The layout version of the journal's records, derived from the names
/// and sizes of their fields; a journal of another layout is refused.
std::uint32_t journal_layout_version();

/// Append-only journal; thread-safe appends.
class Journal {
 public:
  /// Creates (truncates) `path` and writes the header.
  Journal(const std::string& path, const std::string& spec_source, const std::string& spec_resolved);
  /// Opens `path` for appending after its last valid record (a torn tail is
  /// cut off). Throws std::runtime_error if it is not a journal.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  void append_column(std::uint64_t job, std::span<const engine::TrimPoint> column, const std::string& message);
  void append_transition(std::uint64_t job, const outputs::TransitionCase& c);
  /// Flushes to stable storage (fdatasync).
  void sync();

  /// Reads a journal. Throws std::runtime_error naming the problem (not a
  /// journal, no intact header, written by a build of another layout).
  static JournalContents read(const std::string& path);

 private:
  void append(std::uint8_t kind, std::uint64_t job, const std::string& payload);
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace tailsweep::jobs
