// Progress reporting thread.
#include "tailsweep/jobs/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <limits>

namespace tailsweep::jobs {
namespace {

std::string human_duration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else if (s < 100 * 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  else std::snprintf(buf, sizeof buf, "%.0fh", s / 3600);
  return buf;
}

std::string format(const char* f, auto... args) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

}  // namespace

bool is_terminal(int fd) { return ::isatty(fd) == 1; }

Progress::Progress(std::ostream& out, std::string unit, std::vector<ProgressKind> kinds, int workers,
                   bool interactive, std::chrono::milliseconds period)
    : out_(out), unit_(std::move(unit)), kinds_(std::move(kinds)), workers_(std::max(workers, 1)),
      interactive_(interactive), period_(period), start_(std::chrono::steady_clock::now()),
      done_(new std::atomic<std::uint64_t>[kinds_.size()]()), timed_(new std::atomic<std::uint64_t>[kinds_.size()]()),
      busy_ns_(new std::atomic<std::uint64_t>[kinds_.size()]()),
      thread_([this] { loop(); }) {}

Progress::~Progress() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  const std::string s = line();
  if (interactive_) out_ << "\r" << s << std::string(kProgressWidth - s.size(), ' ');
  else out_ << s;
  out_ << "\n" << std::flush;
}

void Progress::add(std::size_t kind, std::uint64_t n, double busy_s) {
  done_[kind].fetch_add(n, std::memory_order_relaxed);
  timed_[kind].fetch_add(n, std::memory_order_relaxed);
  busy_ns_[kind].fetch_add(static_cast<std::uint64_t>(std::max(busy_s, 0.0) * 1e9), std::memory_order_relaxed);
}

double Progress::eta_s() const {
  const auto mean_cost = [&](std::size_t k) {  // seconds per unit; < 0: not sampled
    const auto n = timed_[k].load(std::memory_order_relaxed);
    return n ? 1e-9 * static_cast<double>(busy_ns_[k].load(std::memory_order_relaxed)) / static_cast<double>(n) : -1.0;
  };
  double cheapest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < kinds_.size(); ++k)
    if (const double m = mean_cost(k); m >= 0) cheapest = std::min(cheapest, m);
  if (cheapest == std::numeric_limits<double>::infinity()) return -1;
  double work = 0;
  for (std::size_t k = 0; k < kinds_.size(); ++k) {
    const auto n = done_[k].load(std::memory_order_relaxed);
    if (n >= kinds_[k].total) continue;
    const double m = mean_cost(k);
    work += static_cast<double>(kinds_[k].total - n) * (m >= 0 ? m : cheapest);
  }
  return work / workers_;
}

std::string Progress::line() const {
  std::uint64_t done = 0, total = 0;
  for (std::size_t k = 0; k < kinds_.size(); ++k) {
    done += done_[k].load(std::memory_order_relaxed);
    total += kinds_[k].total;
  }
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double pct = total ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  // Parts by priority: the first ones are always kept; the later ones are
  // dropped, last first, until the line fits.
  std::vector<std::string> parts{format("%llu/%llu %s (%.1f%%)", static_cast<unsigned long long>(done),
                                        static_cast<unsigned long long>(total), unit_.c_str(), pct)};
  if (const double eta = eta_s(); done < total && eta >= 0) parts.push_back("ETA " + human_duration(eta));
  if (const std::uint64_t failed = failed_.load(std::memory_order_relaxed); failed > 0)
    parts.push_back(std::to_string(failed) + " failed");
  if (const std::uint64_t reused = reused_.load(std::memory_order_relaxed); reused > 0)
    parts.push_back(std::to_string(reused) + " reused");
  if (kinds_.size() > 1) {
    std::string detail;
    for (std::size_t k = 0; k < kinds_.size(); ++k)
      detail += (k ? ", " : "") + kinds_[k].name + " " + std::to_string(done_[k].load(std::memory_order_relaxed)) +
                "/" + std::to_string(kinds_[k].total);
    parts.push_back("[" + detail + "]");
  }
  const double rate = t > 0 ? static_cast<double>(done) / t : 0.0;
  parts.push_back(format(rate >= 100 ? "%.0f %s/s" : "%.3g %s/s", rate, unit_.c_str()));
  parts.push_back("elapsed " + human_duration(t));
  for (;;) {
    std::string s;
    for (const auto& p : parts) s += (s.empty() ? "" : ", ") + p;
    if (s.size() <= kProgressWidth) return s;
    if (parts.size() == 1) return s.substr(0, kProgressWidth);
    parts.pop_back();
  }
}

void Progress::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, period_, [this] { return stop_; })) {
    // On a terminal the line is redrawn in place: pad over a longer one.
    const std::string s = line();
    if (interactive_) out_ << "\r" << s << std::string(kProgressWidth - s.size(), ' ') << std::flush;
    else out_ << s << "\n" << std::flush;
  }
}

}  // namespace tailsweep::jobs
