// The crash-safe journal of a run (OUT.journal beside OUT.part): a header
// (layout version, build id, the spec), then one checksummed record per
// finished job, appended with write(2) so
// that a killed process loses at most the jobs in flight. `tailsweep
// resume` reloads the finished jobs from it and runs the rest; the HDF5
// file is rebuilt, never trusted after a crash.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/jobs/job_identity.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::jobs {

/// A finished static job: its column and, if it failed, why.
struct JournalColumn {
  std::vector<engine::TrimPoint> points;
  std::string message;
};

/// Which shard of a spec's jobs a run computes: shard `index` (0-based) of
/// `count`; {0, 1}: all of them.
struct Shard {
  std::uint32_t index = 0;
  std::uint32_t count = 1;
  bool operator==(const Shard&) const = default;
};

/// What a journal holds.
struct JournalContents {
  std::string build_id;       ///< the build that wrote it (tailsweep/jobs/build.hpp)
  std::string spec_source;    ///< the spec as written (JSON)
  std::string spec_resolved;  ///< the spec with the vehicle resolved to its parameters (JSON)
  std::uint32_t result_version = 0;  ///< engine::kResultVersion of the build that wrote it
  Shard shard;                ///< the jobs the run computes
  std::map<std::uint64_t, JournalColumn> columns;                      ///< by job index
  std::map<std::uint64_t, outputs::TransitionCase> transitions;        ///< by job index
  std::map<std::uint64_t, JobId> ids;                                  ///< identity of each job above
  std::uint64_t dropped_records = 0;  ///< damaged records (checksum, values out of range) skipped
  std::uint64_t discarded_bytes = 0;  ///< after the last intact record: a torn tail, dropped
};

/// The layout version of the journal's records, derived from the names
/// and sizes of their fields; a journal of another layout is refused.
std::uint32_t journal_layout_version();

/// A job's record payload, exactly as the journal stores it: how results
/// travel between the ranks of an MPI run.
std::string encode_column_record(const JobId& id, std::span<const engine::TrimPoint> column,
                                 const std::string& message);
std::string encode_transition_record(const JobId& id, const outputs::TransitionCase& c);
/// Decodes what the two above encoded (into `column` or `transition`,
/// `id`); throws std::runtime_error for a damaged payload.
void decode_column_record(std::string_view payload, JobId& id, JournalColumn& column);
void decode_transition_record(std::string_view payload, JobId& id, outputs::TransitionCase& transition);

/// Append-only journal; thread-safe appends.
class Journal {
 public:
  /// Creates (truncates) `path` and writes the header.
  Journal(const std::string& path, const std::string& spec_source, const std::string& spec_resolved,
          Shard shard = {});
  /// Opens `path` for appending after its last valid record (a torn tail is
  /// cut off). Throws std::runtime_error if it is not a journal.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// Appends finished job `job` of identity `id`.
  void append_column(std::uint64_t job, const JobId& id, std::span<const engine::TrimPoint> column,
                     const std::string& message);
  void append_transition(std::uint64_t job, const JobId& id, const outputs::TransitionCase& c);
  /// Flushes to stable storage (fdatasync). Throws std::runtime_error
  /// naming the journal if that fails.
  void sync();
  const std::string& path() const { return path_; }

  /// Reads a journal. Throws std::runtime_error naming the problem (not a
  /// journal, no intact header, written by a build of another layout).
  static JournalContents read(const std::string& path);
  /// Reads a journal held in memory (a file's /provenance/job_records);
  /// `name` names it in errors.
  static JournalContents parse(const std::vector<unsigned char>& bytes, const std::string& name);

 private:
  void append(std::uint8_t kind, std::uint64_t job, const std::string& payload);
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace tailsweep::jobs
