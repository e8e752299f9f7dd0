// Progress line on a stream: done/total, rate, ETA and failures, at most
// kProgressWidth characters; redrawn in place on a terminal, one plain
// line per period otherwise (a log file).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

namespace tailsweep::jobs {

/// Longest progress line: fits an 80-column terminal with the cursor.
inline constexpr std::size_t kProgressWidth = 79;

/// One kind of counted work (transition jobs, static jobs) and its total.
struct ProgressKind {
  std::string name;
  std::uint64_t total = 0;
};

class Progress {
 public:
  /// `unit` names what is counted ("jobs", "points"); with more than one
  /// kind the line shows each kind's count. `workers` run in parallel (the
  /// ETA divides the remaining work among them). `interactive` redraws one
  /// line in place.
  Progress(std::ostream& out, std::string unit, std::vector<ProgressKind> kinds, int workers, bool interactive,
           std::chrono::milliseconds period);
  ~Progress();  ///< prints the final line and stops the thread
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// `n` units of kind `kind` finished, taking `busy_s` seconds of one
  /// worker. The ETA weights each kind's remaining units by its mean cost
  /// so far (a kind not yet sampled costs as the cheapest sampled one).
  /// Thread-safe, lock-free.
  void add(std::size_t kind, std::uint64_t n, double busy_s);
  /// `n` units of kind `kind` done before (reloaded by a resume): counted,
  /// but not in the mean cost. Thread-safe, lock-free.
  void add_reloaded(std::size_t kind, std::uint64_t n) { done_[kind].fetch_add(n, std::memory_order_relaxed); }
  /// `n` units of kind `kind` copied from an earlier file (run --reuse):
  /// counted and shown as "N reused", not in the mean cost. Thread-safe.
  void add_reused(std::size_t kind, std::uint64_t n) {
    done_[kind].fetch_add(n, std::memory_order_relaxed);
    reused_.fetch_add(n, std::memory_order_relaxed);
  }
  /// Counts failed units (shown as "N failed"); thread-safe, lock-free.
  void add_failed(std::uint64_t n) { failed_.fetch_add(n, std::memory_order_relaxed); }

  /// The line as printed now (for tests).
  std::string line() const;
  /// Seconds of work left by the per-kind mean costs; < 0 while unknown.
  double eta_s() const;

 private:
  void loop();
  std::ostream& out_;
  std::string unit_;
  std::vector<ProgressKind> kinds_;
  int workers_;
  bool interactive_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point start_;
  std::unique_ptr<std::atomic<std::uint64_t>[]> done_;     // per kind
  std::unique_ptr<std::atomic<std::uint64_t>[]> timed_;    // per kind: units that add() timed
  std::unique_ptr<std::atomic<std::uint64_t>[]> busy_ns_;  // per kind: their worker time
  std::atomic<std::uint64_t> failed_{0};
  std::atomic<std::uint64_t> reused_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

/// True if the file descriptor is a terminal.
bool is_terminal(int fd);

}  // namespace tailsweep::jobs
