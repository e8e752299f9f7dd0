// Progress reporting thread.
#include "tailsweep/jobs/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace tailsweep::jobs {
namespace {

std::string human_duration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}

}  // namespace

bool is_terminal(int fd) { return ::isatty(fd) == 1; }

Progress::Progress(std::ostream& out, std::string unit, std::uint64_t total, bool interactive,
                   std::chrono::milliseconds period)
    : out_(out), unit_(std::move(unit)), total_(total), interactive_(interactive), period_(period),
      start_(std::chrono::steady_clock::now()), thread_([this] { loop(); }) {}

Progress::~Progress() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  out_ << (interactive_ ? "\r" : "") << line() << "\n" << std::flush;
}

std::string Progress::line() const {
  const std::uint64_t done = done_.load(std::memory_order_relaxed);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = t > 0 ? static_cast<double>(done) / t : 0.0;
  char buf[160];
  const double pct = total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  std::snprintf(buf, sizeof buf, "%llu/%llu %s (%.1f%%), %.0f %s/s, elapsed %s",
                static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
                unit_.c_str(), pct, rate, unit_.c_str(), human_duration(t).c_str());
  std::string s = buf;
  if (const std::uint64_t failed = failed_.load(std::memory_order_relaxed); failed > 0)
    s += ", " + std::to_string(failed) + " failed";
  if (done < total_ && rate > 0) s += ", ETA " + human_duration(static_cast<double>(total_ - done) / rate);
  if (detail_) s += " [" + detail_() + "]";
  return s;
}

void Progress::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, period_, [this] { return stop_; })) {
    out_ << (interactive_ ? "\r" : "") << line() << (interactive_ ? "" : "\n") << std::flush;
  }
}

}  // namespace tailsweep::jobs
