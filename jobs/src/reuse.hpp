// Finished jobs of earlier sweep files, found by identity (private to the
// jobs layer): what run --reuse copies and merge assembles. The jobs are
// read from the files' /provenance/job_records (the journal's encoding,
// exactly as computed); those of another engine result version are
// skipped, never matched.
#pragma once

#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "tailsweep/jobs/journal.hpp"

namespace tailsweep::jobs::internal {

/// The finished jobs of a sweep file with its header.
struct FileJobs {
  std::string path;
  JournalContents contents;
};

/// Reads the job records of the sweep file `path`. Throws
/// std::runtime_error naming the file when it has none (written before
/// job identities) or they do not parse.
FileJobs read_file_jobs(const std::string& path);

class ReusePool {
 public:
  /// The jobs of `files`; files of another engine result version are
  /// skipped, each with a notice on `notices` saying how many jobs and why.
  ReusePool(std::vector<FileJobs> files, std::ostream& notices);

  /// The finished job of identity `id`, nullptr if none.
  const outputs::TransitionCase* transition(const JobId& id) const;
  const JournalColumn* column(const JobId& id) const;
  /// Jobs on offer, and jobs skipped for another engine result version.
  std::size_t size() const { return transitions_.size() + columns_.size(); }
  std::size_t skipped() const { return skipped_; }

 private:
  std::vector<FileJobs> files_;
  std::map<JobId, const outputs::TransitionCase*> transitions_;
  std::map<JobId, const JournalColumn*> columns_;
  std::size_t skipped_ = 0;
};

}  // namespace tailsweep::jobs::internal
