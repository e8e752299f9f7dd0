// The happens-before edges of TBB's task hand-offs, told to ThreadSanitizer.
// Debian's libtbb is not instrumented, so TSan does not see that TBB orders
// what the caller wrote before spawning tasks (parallel_for,
// task_group::run, arena.execute) before every task body, and every body
// before the end of the wait. TaskEdges states exactly these two edges at
// our own task boundaries: the caller releases one sync object before the
// spawn, each body acquires it as it starts; each body releases a second one
// as it ends, the caller acquires it after the wait. Bodies get no edge
// between them, so races between bodies stay visible. Compiled only under
// TSan; elsewhere body() returns the body unchanged and the rest is empty.
#pragma once

#include <utility>

#if defined(__SANITIZE_THREAD__)
#define TAILSWEEP_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TAILSWEEP_TSAN 1
#endif
#endif

#ifdef TAILSWEEP_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace tailsweep::jobs::internal {

/// One spawn-and-wait of TBB tasks. Construct it just before the spawn (it
/// releases what the caller wrote), wrap each task body in body(), call
/// joined() after the wait returns. Must outlive every body it wrapped.
class TaskEdges {
 public:
  TaskEdges() { release(&spawned_); }
  TaskEdges(const TaskEdges&) = delete;
  TaskEdges& operator=(const TaskEdges&) = delete;

  /// `f` (any arguments: a parallel_for index or range, none for
  /// task_group::run) acquiring the spawn as it starts and releasing its
  /// end as it returns or throws.
  template <class F>
  auto body(F f) {
#ifdef TAILSWEEP_TSAN
    return [this, f = std::move(f)](auto&&... args) {
      acquire(&spawned_);
      const Ends ends{this};
      return f(std::forward<decltype(args)>(args)...);
    };
#else
    return f;
#endif
  }

  /// After the wait: every body's writes happen before what follows.
  void joined() { acquire(&ended_); }

 private:
#ifdef TAILSWEEP_TSAN
  struct Ends {
    TaskEdges* edges;
    ~Ends() { release(&edges->ended_); }
  };
  static void release(char* sync) { __tsan_release(sync); }
  static void acquire(char* sync) { __tsan_acquire(sync); }
#else
  static void release(char*) {}
  static void acquire(char*) {}
#endif
  char spawned_ = 0;  // sync objects: only their addresses are used
  char ended_ = 0;
};

}  // namespace tailsweep::jobs::internal
