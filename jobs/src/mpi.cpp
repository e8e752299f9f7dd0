// MPI ranks (tailsweep/jobs/mpi.hpp, distribute.hpp). Messages, all on
// MPI_COMM_WORLD: rank 0 broadcasts the spec (as written, resolved); a
// worker sends kResults (its finished chunk, possibly empty: a request for
// work) and rank 0 answers kChunk (job indices, u64; none: stop). A result
// is [job u64][transition u8][length u64][payload], the payload the
// journal's record encoding. Only the main thread of a rank calls MPI
// (MPI_THREAD_FUNNELED); it polls with short sleeps, so that waiting costs
// no core the job threads could use.
#include "tailsweep/jobs/mpi.hpp"

#include <cstdlib>
#include <stdexcept>

#include "distribute.hpp"

#ifdef TAILSWEEP_WITH_MPI
#include <mpi.h>

#include <chrono>
#include <cstring>
#include <thread>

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

/// Waits for `request`, sleeping between tests.
void wait(MPI_Request& request) {
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

void send(const void* data, std::size_t n, int to, int tag) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI: a message of " + std::to_string(n) + " bytes is too long; use smaller chunks");
  MPI_Request r;
  check(MPI_Isend(data, static_cast<int>(n), MPI_BYTE, to, tag, MPI_COMM_WORLD, &r), "MPI_Isend");
  wait(r);
}

/// The next message with `tag` from `from` (MPI_ANY_SOURCE: any); its sender in `source`.
std::string receive(int from, int tag, int& source) {
  MPI_Status status;
  for (int flag = 0;;) {
    check(MPI_Iprobe(from, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (flag) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  int n = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &n), "MPI_Get_count");
  std::string bytes(static_cast<std::size_t>(n), '\0');
  source = status.MPI_SOURCE;
  check(MPI_Recv(bytes.data(), n, MPI_BYTE, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  return bytes;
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
  std::vector<model::Vehicle> vehicles;
  for (std::size_t d = 0; d < spec.design_count(); ++d) vehicles.push_back(spec.design_vehicle(d));
  tbb::task_arena arena(threads > 0 ? threads : tbb::this_task_arena::max_concurrency());
  std::string results;  // the chunk just computed; empty: asks for the first
  for (;;) {
    send(results.data(), results.size(), 0, kResults);
    int from = 0;
    const std::string chunk = receive(0, kChunk, from);
    if (chunk.empty()) return;
    std::vector<std::uint64_t> ids(chunk.size() / sizeof(std::uint64_t));
    std::memcpy(ids.data(), chunk.data(), ids.size() * sizeof(std::uint64_t));
    std::vector<std::string> payloads(ids.size());
    internal::TaskEdges edges;
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, ids.size(), std::size_t{1}, edges.body([&](std::size_t i) {
        const std::size_t j = ids[i];
        const Job job = jobs[j];
        const JobId id = job_id(spec, jobs, j);
        if (job.kind == JobKind::kTransition) {
          payloads[i] = encode_transition_record(id, internal::compute_case(spec, jobs, vehicles, job.index));
        } else {
          const JournalColumn c = internal::compute_column(spec, jobs, vehicles, job.index);
          payloads[i] = encode_column_record(id, c.points, c.message);
        }
      }));
    });
    edges.joined();
    results.clear();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      put<std::uint64_t>(results, ids[i]);
      put<std::uint8_t>(results, jobs[ids[i]].kind == JobKind::kTransition ? 1 : 0);
      put<std::uint64_t>(results, payloads[i].size());
      results += payloads[i];
    }
  }
}

void internal::distribute_jobs(const std::string& spec_source, const std::string& spec_resolved,
                               const std::vector<std::size_t>& order, int threads,
                               const std::function<void(std::size_t)>& compute_local, const ReceiveResult& receive_result,
                               const std::atomic<bool>* stop) {
  std::string source = spec_source, resolved = spec_resolved;
  broadcast(source);
  broadcast(resolved);
  std::atomic<std::size_t> next{0};
  const auto stopped = [&] { return stop && stop->load(); };
  // This rank's threads take one job at a time, the other ranks chunks of
  // as many jobs as they have threads (unknown here: two per core of this
  // rank), from the same longest-first order.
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
  const std::size_t chunk_size = static_cast<std::size_t>(std::max(threads, 1));
  int active = g_ranks - 1;
  try {
    while (active > 0) {
      int from = 0;
      const std::string results = receive(MPI_ANY_SOURCE, kResults, from);
      for (std::size_t at = 0; at < results.size();) {
        const auto job = get<std::uint64_t>(results, at);
        const bool transition = get<std::uint8_t>(results, at) != 0;
        const auto n = get<std::uint64_t>(results, at);
        if (results.size() - at < n) throw std::runtime_error("MPI: a result message is too short");
        receive_result(job, transition, std::string_view(results).substr(at, n));
        at += n;
      }
      std::vector<std::uint64_t> chunk;
      if (!stopped()) {
        const std::size_t first = next.fetch_add(chunk_size);
        for (std::size_t i = first; i < std::min(first + chunk_size, order.size()); ++i) chunk.push_back(order[i]);
      }
      send(chunk.data(), chunk.size() * sizeof(std::uint64_t), from, kChunk);
      if (chunk.empty()) --active;
    }
  } catch (...) {
    local.join();
    throw;
  }
  local.join();
}

#endif

}  // namespace tailsweep::jobs
