// The happens-before edges of TBB's task hand-offs, told to ThreadSanitizer.
// Debian's libtbb is not instrumented, so TSan does not see that TBB orders
// what the caller wrote before spawning tasks (parallel_for,
// task_group::run) before every task body, and every body before the end of
// the wait. TaskEdges states these two edges at our own task boundaries:
// each copy of a body that TBB makes to hand it to a task releases as it is
// made and acquires as it starts to run (so what the spawning or splitting
// thread did before is visible to the body); each body releases one sync
// object as it ends, and the caller acquires it after the wait. Bodies get
// no edge between them, so races between bodies stay visible (one
// imprecision: TBB reuses a task's memory, and a sync object of a reused
// address keeps the earlier releases). Compiled only under TSan; elsewhere
// body() returns the body unchanged and the rest is empty.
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

namespace tailsweep::outputs::internal {

/// One spawn-and-wait of TBB tasks: wrap each task body in body() as it is
/// handed to TBB, call joined() after the wait returns. Must outlive every
/// body it wrapped.
class TaskEdges {
 public:
  TaskEdges() = default;
  TaskEdges(const TaskEdges&) = delete;
  TaskEdges& operator=(const TaskEdges&) = delete;

  /// `f` (called with a parallel_for index, or with nothing by
  /// task_group::run) acquiring, as it starts, what was released when the
  /// copy it runs was made (TBB copies a body into each task it spawns or
  /// splits off: the copy is the hand-off), and releasing its end as it
  /// returns or throws.
  template <class F>
  auto body(F f) {
#ifdef TAILSWEEP_TSAN
    return Body<F>(std::move(f), this);
#else
    return f;
#endif
  }

  /// After the wait: every body's writes happen before what follows.
  void joined() { acquire(&ended_); }

 private:
#ifdef TAILSWEEP_TSAN
  // Each copy releases on its own address as it is made and acquires on it
  // as it is run: the address is known without reading the copy, which
  // another thread wrote.
  template <class F>
  class Body {
   public:
    Body(F f, TaskEdges* edges) : f_(std::move(f)), edges_(edges) { release(this); }
    Body(const Body& other) : f_(other.f_), edges_(other.edges_) { release(this); }
    Body(Body&& other) noexcept : f_(std::move(other.f_)), edges_(other.edges_) { release(this); }
    Body& operator=(const Body&) = delete;
    Body& operator=(Body&&) = delete;
    ~Body() = default;

    template <class... A>
    void operator()(A&&... args) const {
      acquire(const_cast<Body*>(this));
      const Ends ends{edges_};
      f_(std::forward<A>(args)...);
    }

   private:
    F f_;
    TaskEdges* edges_;
  };
  struct Ends {
    TaskEdges* edges;
    ~Ends() { release(&edges->ended_); }
  };
  static void release(void* sync) { __tsan_release(sync); }
  static void acquire(void* sync) { __tsan_acquire(sync); }
#else
  static void acquire(void*) {}
#endif
  char ended_ = 0;  // a sync object: only its address is used
};

}  // namespace tailsweep::outputs::internal
