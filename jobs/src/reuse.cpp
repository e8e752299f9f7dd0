// Finished jobs of earlier files (reuse.hpp).
#include "reuse.hpp"

#include <stdexcept>

#include "tailsweep/engine/result_version.hpp"
#include "tailsweep/outputs/file_info.hpp"

namespace tailsweep::jobs::internal {

FileJobs read_file_jobs(const std::string& path) {
  const std::vector<unsigned char> bytes = outputs::read_job_records(path);
  if (bytes.empty())
    throw std::runtime_error("'" + path + "' holds no job records (/provenance/job_records): it was written by a " +
                             "tailsweep without job identities, so none of its jobs can be found again");
  return {path, Journal::parse(bytes, path + ":/provenance/job_records")};
}

ReusePool::ReusePool(std::vector<FileJobs> files, std::ostream& notices) : files_(std::move(files)) {
  for (const FileJobs& f : files_) {
    const JournalContents& c = f.contents;
    if (c.result_version != engine::kResultVersion) {
      const std::size_t n = c.ids.size();
      skipped_ += n;
      notices << "tailsweep: --reuse " << f.path << ": " << n << " job(s) skipped: computed by engine result version "
              << c.result_version << ", this build computes version " << engine::kResultVersion
              << " (its results may differ), so they run again\n";
      continue;
    }
    for (const auto& [job, t] : c.transitions) transitions_.emplace(c.ids.at(job), &t);
    for (const auto& [job, column] : c.columns) columns_.emplace(c.ids.at(job), &column);
  }
}

const outputs::TransitionCase* ReusePool::transition(const JobId& id) const {
  const auto it = transitions_.find(id);
  return it == transitions_.end() ? nullptr : it->second;
}

const JournalColumn* ReusePool::column(const JobId& id) const {
  const auto it = columns_.find(id);
  return it == columns_.end() ? nullptr : it->second;
}

}  // namespace tailsweep::jobs::internal
