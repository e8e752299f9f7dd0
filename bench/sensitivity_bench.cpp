// Cost of the design sensitivities against what they save: the corridor
// ends of one pitch row with and without their derivatives for every
// parameter, and one forward J1 transition solve against the whole
// sensitivity set of its answer (every parameter). Targets (issue 13): the
// corridor's derivatives under 20 % of the envelope's time, a transition's
// under the time of one extra solve.
#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "tailsweep/engine/sensitivity.hpp"
#include "tailsweep/model/units.hpp"

namespace {

using namespace tailsweep;

/// The -90 degree row of the paper's grid (0..30 m/s, 300 airspeeds).
struct Row {
  double pitch = model::deg_to_rad(-90.0);
  std::vector<double> airspeed;
  std::vector<std::uint8_t> trimmed;
  std::vector<engine::TrimVariables> roots;
  Row() {
    const model::Vehicle v;
    const engine::TrimOptions o;
    for (int a = 0; a < 300; ++a) {
      airspeed.push_back(30.0 * a / 299);
      const engine::TrimPoint p = engine::trim_point(v, airspeed.back(), pitch, o);
      trimmed.push_back(p.status == engine::TrimStatus::kTrimmed);
      roots.push_back(trimmed.back() ? engine::trim_variables(v, airspeed.back(), p) : engine::TrimVariables{});
    }
  }
};

const Row& row() {
  static const Row r;
  return r;
}

void BM_RowTrims(benchmark::State& state) {
  const model::Vehicle v;
  const engine::TrimOptions o;
  const std::vector<double> pitch{row().pitch};
  for (auto _ : state)
    for (const double V : row().airspeed) benchmark::DoNotOptimize(engine::trim_airspeed_column(v, V, pitch, o));
}
BENCHMARK(BM_RowTrims)->Unit(benchmark::kMillisecond);

void BM_RowIntervals(benchmark::State& state) {
  const model::Vehicle v;
  const engine::TrimOptions o;
  const Row& r = row();
  for (auto _ : state)
    benchmark::DoNotOptimize(engine::row_intervals(v, o, r.pitch, r.airspeed, r.trimmed, r.roots));
}
BENCHMARK(BM_RowIntervals)->Unit(benchmark::kMillisecond);

void BM_RowEndSensitivities(benchmark::State& state) {
  const model::Vehicle v;
  const engine::TrimOptions o;
  const Row& r = row();
  std::vector<engine::IntervalEndPoints> ends;
  engine::row_intervals(v, o, r.pitch, r.airspeed, r.trimmed, r.roots, &ends);
  for (auto _ : state)
    for (const auto& e : ends)
      for (const auto* end : {&e.lo, &e.hi})
        if (*end) benchmark::DoNotOptimize(engine::end_sensitivity(v, r.pitch, **end));
}
BENCHMARK(BM_RowEndSensitivities)->Unit(benchmark::kMicrosecond);

engine::TransitionOptions forward_j1() {
  engine::TransitionOptions o;
  o.objective = engine::Objective::kForwardJ1;
  return o;
}

void BM_TransitionSolve(benchmark::State& state) {
  const model::Vehicle v;
  const engine::TransitionOptions o = forward_j1();
  for (auto _ : state) benchmark::DoNotOptimize(engine::solve_transition(v, o));
}
BENCHMARK(BM_TransitionSolve)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_TransitionSensitivities(benchmark::State& state) {
  const model::Vehicle v;
  const engine::TransitionOptions o = forward_j1();
  const engine::TransitionResult r = engine::solve_transition(v, o);
  std::vector<std::size_t> all(model::kParameterCount);
  std::iota(all.begin(), all.end(), std::size_t{0});
  for (auto _ : state) benchmark::DoNotOptimize(engine::transition_sensitivity(v, o, r, all));
}
BENCHMARK(BM_TransitionSensitivities)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
