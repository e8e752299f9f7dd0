// Transition sensitivities against central differences of full re-solves
// (relative step 1e-3) on the reference vehicle: forward J1 with ten
// intervals, one start, each SLSQP run to a relative change of 1e-10 so
// that the re-solves' optimal values are far more precise than the
// difference quotient needs. The optimal value's derivative (Lagrangian at
// the optimum) must match to 2 % for the mass and the zero-lift drag.
#include <cmath>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "tailsweep/engine/sensitivity.hpp"

namespace tailsweep::engine {
namespace {

TEST(TransitionSensitivity, OptimalValueMatchesCentralDifferencesOfReSolves) {
  const model::Vehicle v;
  TransitionOptions o;
  o.objective = Objective::kForwardJ1;
  o.intervals = 10;
  o.starts = 1;
  o.tolerance = 1e-10;
  const TransitionResult r = solve_transition(v, o);
  ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
  std::vector<std::size_t> parameters;
  const std::vector<std::string_view> keys{"m", "CD0"};
  for (const std::string_view key : keys)
    parameters.push_back(static_cast<std::size_t>(model::find_parameter(key) - model::parameter_table().data()));
  const TransitionSensitivity s = transition_sensitivity(v, o, r, parameters);
  ASSERT_EQ(s.d_objective.size(), keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const model::ParameterInfo& info = model::parameter_table()[parameters[k]];
    const double p0 = model::get_file_value(v, info);
    const double h = 1e-3 * std::abs(p0);
    model::Vehicle plus = v, minus = v;
    model::set_file_value(plus, info, p0 + h);
    model::set_file_value(minus, info, p0 - h);
    const TransitionResult a = solve_transition(plus, o), b = solve_transition(minus, o);
    ASSERT_EQ(a.status, TransitionStatus::kConverged) << a.message;
    ASSERT_EQ(b.status, TransitionStatus::kConverged) << b.message;
    const double fd = (a.objective_value - b.objective_value) / (2 * h);
    EXPECT_NEAR(s.d_objective[k], fd, 0.02 * std::abs(fd)) << keys[k];
    EXPECT_TRUE(std::isfinite(s.d_t_final[k]) && std::isfinite(s.d_dh_final[k])) << keys[k];
  }
}

TEST(TransitionSensitivity, ACaseThatDidNotConvergeHasNone) {
  TransitionResult r;
  r.status = TransitionStatus::kNotConverged;
  const std::vector<std::size_t> parameters{0};
  const TransitionSensitivity s = transition_sensitivity(model::Vehicle{}, TransitionOptions{}, r, parameters);
  EXPECT_FALSE(s.valid);
  EXPECT_TRUE(std::isnan(s.d_objective[0]) && std::isnan(s.d_t_final[0]));
}

}  // namespace
}  // namespace tailsweep::engine
