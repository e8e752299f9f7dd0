// Progress line on a stream: done/total, rate and ETA; redrawn in place on
// a terminal, a plain periodic line otherwise.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

namespace tailsweep::jobs {

class Progress {
 public:
  /// `unit` names what is counted ("points"); `interactive` redraws one line.
  Progress(std::ostream& out, std::string unit, std::uint64_t total, bool interactive,
           std::chrono::milliseconds period);
  ~Progress();  ///< prints the final line and stops the thread
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Thread-safe, lock-free.
  void add(std::uint64_t n) { done_.fetch_add(n, std::memory_order_relaxed); }
  /// Counts failed units (shown as "N failed"); thread-safe, lock-free.
  void add_failed(std::uint64_t n) { failed_.fetch_add(n, std::memory_order_relaxed); }

  /// Extra text appended to every line (e.g. counts per job kind); called
  /// from the progress thread, so it must be thread-safe. Set before work.
  void set_detail(std::function<std::string()> detail) { detail_ = std::move(detail); }

  /// The line as printed now (for tests).
  std::string line() const;

 private:
  void loop();
  std::ostream& out_;
  std::string unit_;
  std::uint64_t total_;
  bool interactive_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<std::uint64_t> done_{0};
  std::atomic<std::uint64_t> failed_{0};
  std::function<std::string()> detail_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

/// True if the file descriptor is a terminal.
bool is_terminal(int fd);

}  // namespace tailsweep::jobs
