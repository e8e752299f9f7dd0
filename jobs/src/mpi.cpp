// MPI ranks (tailsweep/jobs/mpi.hpp, distribute.hpp). Messages, all on
// MPI_COMM_WORLD: rank 0 broadcasts the spec (as written, resolved); a
// worker sends kResults ([want u64][last u8] and the results finished since
// its last message) and rank 0 answers each with want > 0 by kChunk (at
// most `want` job indices, u64; none: no more jobs). A worker asks while
// fewer jobs than threads wait in its queue, so that its threads never
// wait for a round trip, and says `last` once it has sent every result. A
// result is [job u64][transition u8][length u64][payload], the payload the
// journal's record encoding. Only the main thread of a rank calls MPI
// (MPI_THREAD_FUNNELED); it polls with sleeps that grow while nothing
// happens, so that waiting costs no core the job threads could use.
#include "tailsweep/jobs/mpi.hpp"

#include <cstdlib>
#include <stdexcept>

#include "distribute.hpp"

#ifdef TAILSWEEP_WITH_MPI
#include <mpi.h>
#include <sched.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <iostream>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "compute.hpp"
#include "tsan_edges.hpp"
#include "tailsweep/jobs/job_identity.hpp"
#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/jobs/spec.hpp"
#endif

namespace tailsweep::jobs {
namespace {

int g_ranks = 1;

/// Whether an MPI launcher (Open MPI's mpirun, a PMI/PMIx one such as srun) started this process.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

bool mpi_built() {
#ifdef TAILSWEEP_WITH_MPI
  return true;
#else
  return false;
#endif
}

int mpi_ranks() { return g_ranks; }

#ifndef TAILSWEEP_WITH_MPI

MpiSession::MpiSession(int&, char**&) {
  if (launched_by_mpi() && std::getenv("OMPI_COMM_WORLD_SIZE") && std::atoi(std::getenv("OMPI_COMM_WORLD_SIZE")) > 1)
    throw std::runtime_error("started by an MPI launcher with several ranks, but this tailsweep was built without "
                             "MPI (TAILSWEEP_WITH_MPI=OFF): rebuild with libopenmpi-dev, or run one process");
}
MpiSession::~MpiSession() = default;
void serve_jobs(int) { throw std::logic_error("serve_jobs: built without MPI"); }
void abort_ranks(int) {}

void internal::distribute_jobs(const std::string&, const std::string&, const std::vector<std::size_t>&, int,
                               const std::function<void(std::size_t)>&, const ReceiveResult&,
                               const std::atomic<bool>*) {
  throw std::logic_error("distribute_jobs: built without MPI");
}

#else

namespace {

constexpr int kResults = 1;
constexpr int kChunk = 2;

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

/// The pause between two polls of a waiting rank: from 20 us, doubling
/// while nothing happens, up to 1 ms. A waiting rank so wakes at most a
/// thousand times a second (Open MPI's blocking calls would spin on a core
/// the job threads need); while messages flow it answers within tens of
/// microseconds.
class Backoff {
 public:
  void pause() {
    std::this_thread::sleep_for(delay_);
    delay_ = std::min(2 * delay_, kLongest);
  }
  void reset() { delay_ = kShortest; }

 private:
  static constexpr std::chrono::microseconds kShortest{20}, kLongest{1000};
  std::chrono::microseconds delay_ = kShortest;
};

/// Waits for `request`, pausing between tests.
void wait(MPI_Request& request) {
  Backoff backoff;
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    backoff.pause();
  }
}

MPI_Request start_send(const void* data, std::size_t n, int to, int tag) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI: a message of " + std::to_string(n) + " bytes is too long; use fewer threads per rank");
  MPI_Request r;
  check(MPI_Isend(data, static_cast<int>(n), MPI_BYTE, to, tag, MPI_COMM_WORLD, &r), "MPI_Isend");
  return r;
}

void send(const void* data, std::size_t n, int to, int tag) {
  MPI_Request r = start_send(data, n, to, tag);
  wait(r);
}

/// The next message with `tag` from `from` (MPI_ANY_SOURCE: any) if one
/// has arrived, its sender in `source`.
std::optional<std::string> try_receive(int from, int tag, int& source) {
  MPI_Status status;
  int flag = 0;
  check(MPI_Iprobe(from, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return std::nullopt;
  int n = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &n), "MPI_Get_count");
  std::string bytes(static_cast<std::size_t>(n), '\0');
  source = status.MPI_SOURCE;
  MPI_Request r;
  check(MPI_Irecv(bytes.data(), n, MPI_BYTE, source, tag, MPI_COMM_WORLD, &r), "MPI_Irecv");
  wait(r);
  return bytes;
}

/// The next message with `tag` from `from`, waiting for it.
std::string receive(int from, int tag, int& source) {
  for (Backoff backoff;; backoff.pause())
    if (std::optional<std::string> m = try_receive(from, tag, source)) return std::move(*m);
}

void broadcast(std::string& text) {
  std::uint64_t n = text.size();
  check(MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  text.resize(n);
  check(MPI_Bcast(text.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

template <class T>
void put(std::string& out, const T& x) {
  out.append(reinterpret_cast<const char*>(&x), sizeof x);
}
template <class T>
T get(std::string_view in, std::size_t& at) {
  if (in.size() - at < sizeof(T)) throw std::runtime_error("MPI: a result message is too short");
  T x;
  std::memcpy(&x, in.data() + at, sizeof x);
  at += sizeof x;
  return x;
}

/// Warns when this rank's CPU binding gives it fewer CPUs than `threads`
/// (mpirun binds each rank to one core when it starts two, to a socket
/// beyond): its threads would share them.
void warn_if_bound_below(int threads) {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) != 0 || CPU_COUNT(&set) >= threads) return;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::cerr << "tailsweep: MPI rank " << rank << " is bound to " << CPU_COUNT(&set) << " CPU(s) but runs " << threads
            << " threads, which share them: start it with mpirun --map-by slot:PE=" << threads
            << " (or --bind-to none)\n";
}

/// The head of a worker's kResults message: how many more jobs it asks
/// for (0: none, rank 0 does not answer) and whether it is its last.
struct Request {
  std::uint64_t want = 0;
  std::uint8_t last = 0;
};

/// A worker rank's jobs: its main thread (the only one calling MPI) queues
/// the jobs rank 0 hands out and collects the encoded results; the job
/// threads take the queued jobs one at a time.
class WorkQueue {
 public:
  void push(const std::vector<std::uint64_t>& jobs) {
    {
      const std::lock_guard lock(mutex_);
      queued_.insert(queued_.end(), jobs.begin(), jobs.end());
      given_ += jobs.size();
    }
    ready_.notify_all();
  }
  /// No more jobs will come: the threads leave once the queue is empty.
  void close() {
    {
      const std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }
  /// The next job for a thread; none once closed and empty.
  std::optional<std::uint64_t> take() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queued_.empty() || closed_; });
    if (queued_.empty()) return std::nullopt;
    const std::uint64_t j = queued_.front();
    queued_.pop_front();
    return j;
  }
  void finished(std::string encoded) {
    const std::lock_guard lock(mutex_);
    results_ += encoded;
    ++done_;
  }
  /// Jobs queued, not started.
  std::size_t waiting() {
    const std::lock_guard lock(mutex_);
    return queued_.size();
  }
  /// The results finished since the last call; `all` set when every job
  /// given was finished.
  std::string results(bool& all) {
    const std::lock_guard lock(mutex_);
    all = done_ == given_;
    return std::exchange(results_, {});
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::uint64_t> queued_;
  std::string results_;  // [job u64][transition u8][length u64][payload] ...
  std::size_t given_ = 0, done_ = 0;
  bool closed_ = false;
};

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  g_ranks = size_;
}

MpiSession::~MpiSession() {
  if (initialised_) MPI_Finalize();
}

void abort_ranks(int status) {
  if (g_ranks > 1) MPI_Abort(MPI_COMM_WORLD, status);
}

void serve_jobs(int threads) {
  std::string source, resolved;
  broadcast(source);
  broadcast(resolved);
  Spec spec = parse_spec(nlohmann::ordered_json::parse(resolved), SpecOptions{.allow_large = true});
  spec.source = nlohmann::ordered_json::parse(source);
  const JobList jobs(spec);
  const std::vector<JobId> ids = job_ids(spec, jobs);
  std::vector<model::Vehicle> vehicles;
  for (std::size_t d = 0; d < spec.design_count(); ++d) vehicles.push_back(spec.design_vehicle(d));
  const int n_threads = threads > 0 ? threads : tbb::this_task_arena::max_concurrency();
  warn_if_bound_below(n_threads);
  WorkQueue queue;
  // The job threads: each takes the next queued job, so that a long job
  // holds only its own thread (no rank waits for the slowest of a chunk).
  std::thread computing([&] {
    tbb::task_arena arena(n_threads);
    internal::TaskEdges edges;
    arena.execute([&] {
      tbb::task_group workers;
      for (int t = 0; t < n_threads; ++t)
        workers.run(edges.body([&] {
          while (const std::optional<std::uint64_t> j = queue.take()) {
            const Job job = jobs[*j];
            std::string result;
            const auto add = [&](std::uint64_t job_index, bool transition, const std::string& payload) {
              put<std::uint64_t>(result, job_index);
              put<std::uint8_t>(result, transition ? 1 : 0);
              put<std::uint64_t>(result, payload.size());
              result += payload;
            };
            if (job.kind == JobKind::kTransition) {  // the seed group of its first case, one result per case
              const std::size_t g = jobs.group_of(job.index);
              const std::vector<outputs::TransitionCase> cases = internal::compute_group(spec, jobs, vehicles, g);
              for (std::size_t i = 0; i < cases.size(); ++i) {
                const std::size_t cj = jobs.case_job(jobs.groups()[g][i]);
                add(cj, true, encode_transition_record(ids[cj], cases[i]));
              }
            } else {
              const JournalColumn c = internal::compute_column(spec, jobs, vehicles, job.index);
              add(*j, false, encode_column_record(ids[*j], c.points, c.message));
            }
            queue.finished(std::move(result));
          }
        }));
      workers.wait();
    });
    edges.joined();
  });
  // The main thread: asks for more jobs while fewer than one per thread
  // wait (up to two per thread, so that the threads never wait for a
  // round trip), sends the finished results as they come.
  const auto threads_u = static_cast<std::size_t>(n_threads);
  bool asked = false, no_more = false;
  try {
    for (Backoff backoff;;) {
      bool all = false;
      std::string results = queue.results(all);
      const std::size_t waiting = queue.waiting();
      Request request;
      if (!no_more && !asked && waiting < threads_u) request.want = 2 * threads_u - waiting;
      request.last = no_more && all;
      bool busy = false;
      if (request.want > 0 || request.last || !results.empty()) {
        std::string message;
        put<std::uint64_t>(message, request.want);
        put<std::uint8_t>(message, request.last);
        message += results;
        send(message.data(), message.size(), 0, kResults);
        asked = asked || request.want > 0;
        if (request.last) break;
        busy = true;
      }
      int from = 0;
      if (asked)
        if (const std::optional<std::string> chunk = try_receive(0, kChunk, from)) {
          asked = false;
          busy = true;
          std::vector<std::uint64_t> ids(chunk->size() / sizeof(std::uint64_t));
          std::memcpy(ids.data(), chunk->data(), ids.size() * sizeof(std::uint64_t));
          if (ids.empty()) {
            no_more = true;
            queue.close();
          } else {
            queue.push(ids);
          }
        }
      if (busy) backoff.reset();
      else backoff.pause();
    }
  } catch (...) {
    queue.close();
    computing.join();
    throw;
  }
  computing.join();
}

void internal::distribute_jobs(const std::string& spec_source, const std::string& spec_resolved,
                               const std::vector<std::size_t>& order, int threads,
                               const std::function<void(std::size_t)>& compute_local, const ReceiveResult& receive_result,
                               const std::atomic<bool>* stop) {
  std::string source = spec_source, resolved = spec_resolved;
  broadcast(source);
  broadcast(resolved);
  warn_if_bound_below(threads);
  std::atomic<std::size_t> next{0};
  const auto stopped = [&] { return stop && stop->load(); };
  // This rank's threads take one job at a time, the other ranks as many as
  // they ask for, from the same longest-first order.
  std::thread local([&] {
    tbb::task_arena arena(threads);
    internal::TaskEdges edges;
    arena.execute([&] {
      tbb::task_group workers;
      for (int t = 0; t < threads; ++t)
        workers.run(edges.body([&] {
          for (std::size_t i = next++; i < order.size() && !stopped(); i = next++) compute_local(order[i]);
        }));
      workers.wait();
    });
    edges.joined();
  });
  const auto ranks = static_cast<std::size_t>(g_ranks);
  // The chunk in flight to each rank (a worker asks again only once it has
  // its chunk; the send completes without waiting for the worker).
  std::vector<std::vector<std::uint64_t>> chunks(ranks);
  std::vector<MPI_Request> sends(ranks, MPI_REQUEST_NULL);
  std::size_t active = ranks - 1;
  try {
    while (active > 0) {
      int from = 0;
      const std::string message = receive(MPI_ANY_SOURCE, kResults, from);
      std::size_t at = 0;
      const auto want = get<std::uint64_t>(message, at);
      const bool last = get<std::uint8_t>(message, at) != 0;
      if (want > 0) {  // answered first, so that the rank's threads go on while its results are recorded here
        const auto r = static_cast<std::size_t>(from);
        wait(sends[r]);
        chunks[r].clear();
        if (!stopped()) {
          // Guided: at most an equal share of what is left, so that at the
          // end no rank holds jobs while another has none.
          const std::size_t left = order.size() - std::min(next.load(), order.size());
          const std::size_t n = std::min<std::size_t>(want, std::max<std::size_t>(1, (left + ranks - 1) / ranks));
          const std::size_t first = next.fetch_add(n);
          for (std::size_t i = first; i < std::min(first + n, order.size()); ++i) chunks[r].push_back(order[i]);
        }
        sends[r] = start_send(chunks[r].data(), chunks[r].size() * sizeof(std::uint64_t), from, kChunk);
      }
      while (at < message.size()) {
        const auto job = get<std::uint64_t>(message, at);
        const bool transition = get<std::uint8_t>(message, at) != 0;
        const auto n = get<std::uint64_t>(message, at);
        if (message.size() - at < n) throw std::runtime_error("MPI: a result message is too short");
        receive_result(job, transition, std::string_view(message).substr(at, n));
        at += n;
      }
      if (last) --active;
    }
    for (MPI_Request& r : sends) wait(r);
  } catch (...) {
    local.join();
    throw;
  }
  local.join();
}

#endif

}  // namespace tailsweep::jobs
