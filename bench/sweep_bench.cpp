// The sweep machinery's overhead: the same static grid trimmed by a plain
// loop over the engine and by run_sweep (spec, task arena, writer thread,
// HDF5, journal), both on one thread; the paper's 300 x 300 envelope
// (examples/paper-envelope.json) at 1 and 2 threads (thread scaling); and
// the corridor alone at 2,000 pitch rows (a boundary-only run) against it.
#include <unistd.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/jobs/runner.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace {

using namespace tailsweep;

jobs::Spec grid() {
  return jobs::parse_spec(nlohmann::ordered_json::parse(
      R"({"axes": {"airspeed": {"start": 0, "stop": 26, "num": 100}, "pitch": {"start": -100, "stop": 10, "num": 300}}})"));
}

void BM_PlainLoop(benchmark::State& state) {
  const jobs::Spec s = grid();
  for (auto _ : state)
    for (std::size_t a = 0; a < s.airspeed_mps.size(); ++a)
      benchmark::DoNotOptimize(engine::trim_airspeed_column(s.base_vehicle, s.airspeed_mps[a], s.pitch_rad, s.trim,
                                                            a * s.pitch_rad.size()));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.point_count()));
}
BENCHMARK(BM_PlainLoop)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// An output path of this process in the temporary folder (benchmarks of
/// other builds may run at the same time).
std::string output_path() {
  return (std::filesystem::temp_directory_path() / ("tailsweep_sweep_bench_" + std::to_string(::getpid()) + ".h5"))
      .string();
}

/// run_sweep of `s` on `threads` threads, the file overwritten each time.
void run(benchmark::State& state, const jobs::Spec& s, int threads) {
  const std::string out = output_path();
  jobs::RunOptions o;
  o.threads = threads;
  o.overwrite = true;
  o.progress = false;
  for (auto _ : state) benchmark::DoNotOptimize(jobs::run_sweep(s, out, o));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.point_count()));
  std::filesystem::remove(out);
}

void BM_RunSweep(benchmark::State& state) { run(state, grid(), 1); }
BENCHMARK(BM_RunSweep)->Unit(benchmark::kMillisecond)->MinTime(2.0);

jobs::Spec paper_grid() { return jobs::load_spec(TAILSWEEP_SOURCE_DIR "/examples/paper-envelope.json"); }

/// The paper grid, 300 x 300 points decided exactly, envelope and rings, at
/// state.range(0) threads (wall time: compare the two rows for the speed-up).
void BM_PaperGrid(benchmark::State& state) { run(state, paper_grid(), static_cast<int>(state.range(0))); }
BENCHMARK(BM_PaperGrid)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(4.0);

/// The corridor of the paper's vehicle alone at 2,000 pitch rows, searched
/// on an airspeed grid of state.range(1) cm/s (boundary_only), at
/// state.range(0) threads.
void BM_BoundaryOnly2000(benchmark::State& state) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(
      R"({"axes": {"airspeed": {"start": 0, "stop": 26},
                   "pitch": {"start": -100, "stop": 10, "num": 2000}}, "boundary_only": true})");
  j["axes"]["airspeed"]["step"] = static_cast<double>(state.range(1)) / 100.0;
  run(state, jobs::parse_spec(j), static_cast<int>(state.range(0)));
}
BENCHMARK(BM_BoundaryOnly2000)
    ->Args({2, 25})
    ->Args({2, 100})
    ->ArgNames({"threads", "step_cm_s"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(4.0);

}  // namespace
