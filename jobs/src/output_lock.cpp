// OutputLock (output_lock.hpp): flock(2) on OUT.lock. The file is removed
// by its holder while locked; a taker that locked a removed file (its inode
// no longer the path's) retries on the new one.
#include "output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tailsweep::jobs::internal {
namespace {

/// The process id the lock file names ("" if it cannot be read).
std::string holder_of(int fd) {
  char buf[32] = {0};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

}  // namespace

std::string lock_path(const std::string& out_path) { return out_path + ".lock"; }

OutputLock::OutputLock(const std::string& out_path) : path_(lock_path(out_path)) {
  for (;;) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw std::runtime_error("cannot create the lock file '" + path_ + "': " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      const std::string pid = holder_of(fd_);
      ::close(fd_);
      fd_ = -1;
      if (e == EWOULDBLOCK)
        throw std::runtime_error("'" + out_path + "' is being written by another tailsweep process" +
                                 (pid.empty() ? std::string() : " (pid " + pid + ")") + ", which holds '" + path_ +
                                 "'; wait for it to finish or stop it first");
      throw std::runtime_error("cannot lock '" + path_ + "': " + std::strerror(e));
    }
    struct stat held{}, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(fd_);  // the holder removed it between our open and flock: take the new one
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int e = errno;
    ::unlink(path_.c_str());
    ::close(fd_);
    throw std::runtime_error("cannot write the lock file '" + path_ + "': " + std::strerror(e));
  }
}

OutputLock::~OutputLock() {
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace tailsweep::jobs::internal
