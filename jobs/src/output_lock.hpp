// An exclusive lock on a run's output (OUT.lock beside OUT.part and
// OUT.journal), taken before the journal or HDF5 touch anything, so that a
// second run or resume of the same output stops at once instead of
// corrupting it.
#pragma once

#include <string>

namespace tailsweep::jobs::internal {

class OutputLock {
 public:
  /// Takes the lock of `out_path` (the file `out_path`.lock, created, holding
  /// this process's id). Throws std::runtime_error naming the process that
  /// holds it, or why the lock file cannot be made.
  explicit OutputLock(const std::string& out_path);
  /// Removes the lock file and releases the lock.
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

/// The lock file of a run writing `out_path`.
std::string lock_path(const std::string& out_path);

}  // namespace tailsweep::jobs::internal
