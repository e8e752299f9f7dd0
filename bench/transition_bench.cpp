// Micro-benchmarks of the transition path: one simulation with and without
// sensitivities, and the whole forward J1 optimisation from hover (n = 20,
// lag), the reference case.
#include <benchmark/benchmark.h>

#include "../engine/src/transition_problem.hpp"
#include "tailsweep/engine/transition.hpp"

namespace {

using namespace tailsweep;

void BM_Simulation(benchmark::State& state) {
  const model::Vehicle v;
  engine::TransitionOptions o;
  const engine::internal::Problem p(v, o, engine::transition_setup(v, o));
  const std::vector<double> x = p.pack(p.setup.guess);
  engine::internal::Evaluation e;
  const bool gradients = state.range(0) != 0;
  for (auto _ : state) {
    engine::internal::evaluate(p, x, gradients, e);
    benchmark::DoNotOptimize(e.cost);
  }
}
BENCHMARK(BM_Simulation)->Arg(0)->Arg(1)->ArgNames({"gradients"})->Unit(benchmark::kMicrosecond);

void BM_ForwardJ1(benchmark::State& state) {
  const model::Vehicle v;
  engine::TransitionOptions o;
  o.actuator = static_cast<model::ActuatorMode>(state.range(0));
  int iterations = 0;
  for (auto _ : state) {
    const engine::TransitionResult r = engine::solve_transition(v, o);
    iterations = r.iterations;
    if (r.status != engine::TransitionStatus::kConverged) state.SkipWithError(r.message.c_str());
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_ForwardJ1)->Arg(0)->Arg(1)->Arg(2)->ArgNames({"actuator"})->Unit(benchmark::kMillisecond);

}  // namespace
