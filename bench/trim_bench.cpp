// Micro-benchmarks of the static-trim path: one residual (double and with
// its exact Jacobian), one feasible and one infeasible trim point, one
// 300-pitch airspeed column, and one point of the `paper` method.
#include <benchmark/benchmark.h>

#include "tailsweep/engine/trim.hpp"
#include "tailsweep/model/units.hpp"

namespace {

using namespace tailsweep;

void BM_Residual(benchmark::State& state) {
  const model::Vehicle v;
  engine::TrimVariables x{0.1, -0.05, 0.3};
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(engine::trim_residual(v, 14.0, -1.2, x));
  }
}
BENCHMARK(BM_Residual);

void BM_ResidualAndJacobian(benchmark::State& state) {
  const model::Vehicle v;
  engine::TrimVariables x{0.1, -0.05, 0.3};
  std::array<double, 3> r;
  std::array<std::array<double, 3>, 3> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    engine::trim_residual_jacobian(v, 14.0, -1.2, x, r, J);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_ResidualAndJacobian);

void BM_TrimPoint(benchmark::State& state, double V, double pitch_deg, engine::TrimMethod m) {
  const model::Vehicle v;
  engine::TrimOptions o;
  o.method = m;
  std::uint64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(engine::trim_point(v, V, model::deg_to_rad(pitch_deg), o, i++));
}
BENCHMARK_CAPTURE(BM_TrimPoint, fast_feasible_V12_pitch_m60, 12.0, -60.0, engine::TrimMethod::kFast);
BENCHMARK_CAPTURE(BM_TrimPoint, fast_infeasible_V15_pitch_m30, 15.0, -30.0, engine::TrimMethod::kFast);
BENCHMARK_CAPTURE(BM_TrimPoint, paper_feasible_V12_pitch_m60, 12.0, -60.0, engine::TrimMethod::kPaper)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrimPoint, paper_infeasible_V15_pitch_m30, 15.0, -30.0, engine::TrimMethod::kPaper)
    ->Unit(benchmark::kMillisecond);

void BM_FastColumn300(benchmark::State& state) {
  const model::Vehicle v;
  const engine::TrimOptions o;
  std::vector<double> pitch;
  for (int i = 0; i < 300; ++i) pitch.push_back(model::deg_to_rad(-100 + 110.0 * i / 299));
  const double V = static_cast<double>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(engine::trim_airspeed_column(v, V, pitch, o));
  state.SetItemsProcessed(state.iterations() * 300);
}
BENCHMARK(BM_FastColumn300)->Arg(0)->Arg(5)->Arg(12)->Arg(20)->Arg(26)->Unit(benchmark::kMicrosecond);

}  // namespace
