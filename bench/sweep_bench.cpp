// The sweep machinery's overhead: the same static grid trimmed by a plain
// loop over the engine and by run_sweep (spec, task arena, writer thread,
// HDF5, journal), both on one thread.
#include <benchmark/benchmark.h>

#include <filesystem>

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

void BM_RunSweep(benchmark::State& state) {
  const jobs::Spec s = grid();
  const std::string out = (std::filesystem::temp_directory_path() / "tailsweep_sweep_bench.h5").string();
  jobs::RunOptions o;
  o.threads = 1;
  o.overwrite = true;
  o.progress = false;
  for (auto _ : state) benchmark::DoNotOptimize(jobs::run_sweep(s, out, o));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.point_count()));
}
BENCHMARK(BM_RunSweep)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
