// Micro-benchmarks of the transition path: the set-up of a forward J1 case
// (start and target trims), one simulation with and without sensitivities,
// the second-order terms of the Lagrangian Hessian, one forward J1 solve from hover (n = 20, one start) per
// actuator mode, and whole multi-start cases of examples/paper-forward.json
// (the default starts; report the median with --benchmark_repetitions); the
// solver argument: 0 SLSQP, 1 Gauss-Newton SQP.
#include <benchmark/benchmark.h>

#include "../engine/src/transition_problem.hpp"
#include "tailsweep/engine/transition.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace {

using namespace tailsweep;

void BM_Setup(benchmark::State& state) {
  const model::Vehicle v;
  const engine::TransitionOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(engine::transition_setup(v, o).thrust0);
}
BENCHMARK(BM_Setup)->Unit(benchmark::kMillisecond);

/// Forward J1 from hover (lag, n = 20) and its default guess (not to be
/// copied: the problem points at the vehicle).
struct DefaultGuess {
  const model::Vehicle v;
  const engine::TransitionOptions o;
  const engine::internal::Problem p{v, o, engine::transition_setup(v, o)};
  const std::vector<double> x = p.pack(p.setup.guess);
};

void BM_Simulation(benchmark::State& state) {
  const DefaultGuess g;
  const engine::internal::Problem& p = g.p;
  const std::vector<double>& x = g.x;
  engine::internal::Evaluation e;
  const bool gradients = state.range(0) != 0;
  for (auto _ : state) {
    engine::internal::evaluate(p, x, gradients, e);
    benchmark::DoNotOptimize(e.cost);
  }
}
BENCHMARK(BM_Simulation)->Arg(0)->Arg(1)->ArgNames({"gradients"})->Unit(benchmark::kMicrosecond);

/// The second-order terms of the Lagrangian Hessian (the SQP's exact
/// curvature), at the default guess with the cost's residual weights.
void BM_Curvature(benchmark::State& state) {
  const DefaultGuess g;
  const engine::internal::Problem& p = g.p;
  const std::vector<double>& x = g.x;
  engine::internal::Evaluation e;
  engine::internal::evaluate(p, x, false, e, true);
  std::vector<double> w(e.residuals.size()), z(e.constraints.size(), 0.0);
  for (std::size_t r = 0; r < w.size(); ++r) w[r] = 2 * e.residuals[r];
  Eigen::MatrixXd M;
  for (auto _ : state) {
    engine::internal::curvature(p, x, w, z, engine::internal::Kink::kAcross, M);
    benchmark::DoNotOptimize(M.data());
  }
}
BENCHMARK(BM_Curvature)->Unit(benchmark::kMicrosecond);

void BM_ForwardJ1(benchmark::State& state) {
  const model::Vehicle v;
  engine::TransitionOptions o;
  o.actuator = static_cast<model::ActuatorMode>(state.range(0));
  o.solver = static_cast<engine::TransitionSolver>(state.range(1));
  o.starts = 1;
  int iterations = 0;
  for (auto _ : state) {
    const engine::TransitionResult r = engine::solve_transition(v, o);
    iterations = r.iterations;
    if (r.status != engine::TransitionStatus::kConverged) state.SkipWithError(r.message.c_str());
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_ForwardJ1)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->ArgNames({"actuator", "solver"})
    ->Unit(benchmark::kMillisecond);

/// One multi-start case of examples/paper-forward.json (index: the argument).
void BM_PaperForwardCase(benchmark::State& state) {
  const jobs::Spec spec = jobs::load_spec(std::string(TAILSWEEP_SOURCE_DIR) + "/examples/paper-forward.json");
  engine::TransitionOptions o = spec.transitions.at(static_cast<std::size_t>(state.range(0))).options;
  o.solver = static_cast<engine::TransitionSolver>(state.range(1));
  for (auto _ : state) {
    const engine::TransitionResult r = engine::solve_transition(spec.base_vehicle, o);
    if (r.status != engine::TransitionStatus::kConverged) state.SkipWithError(r.message.c_str());
  }
}
BENCHMARK(BM_PaperForwardCase)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 10, 1), {0, 1}})
    ->ArgNames({"case", "solver"})->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
