// Transition sensitivities against central differences of full re-solves
// (relative step 1e-3, each warm-started from the answer) on the reference
// vehicle, with the default Gauss-Newton SQP: a forward (J1, from hover to
// level flight: the least-squares start trim and the level-flight target
// trim) and a backward case (J1, from level flight at 16 m/s to hover: the
// start trim), for the mass and the zero-lift drag. Ten intervals (the
// default 20 takes four times as long per solve; the sensitivity's algebra
// does not depend on n) and one start keep each case to about a second. At
// 16 m/s the reference solve is stationary to the tolerance; from the
// paper's 15 m/s it stops on a slow linear tail at optimality 1e-6 (settled,
// not stationary), where no sensitivity is valid.
#include <cmath>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "tailsweep/engine/sensitivity.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

constexpr double kStep = 1e-3;       // relative parameter step of the re-solves (issue 13)
constexpr double kRelative = 0.02;   // accepted relative error (issue 13)
// Re-solves stop at optimality 1e-7 (relative projected gradient), so a
// re-solved quantity y is known to about 1e-7 of its scale and the
// difference quotient to 1e-7 / (2 kStep) = 5e-5 of |y| / |p| per unit
// parameter; a normalised derivative d ln y / d ln p within 1e-3 of the
// re-solves' (twenty times that noise) passes however small it is.
constexpr double kOptimality = 1e-7;
constexpr double kNormalisedFloor = 1e-3;

TransitionOptions forward_j1() {
  TransitionOptions o;
  o.objective = Objective::kForwardJ1;
  o.intervals = 10;
  o.starts = 1;
  o.optimality_tolerance = kOptimality;
  return o;
}

TransitionOptions backward_j1() {
  TransitionOptions o = forward_j1();
  o.objective = Objective::kBackwardJ1;
  o.initial = {0, -16, 0, 0, 0, model::deg_to_rad(-85)};  // level flight at 16 m/s
  return o;
}

std::size_t parameter_index(std::string_view key) {
  return static_cast<std::size_t>(model::find_parameter(key) - model::parameter_table().data());
}

/// The four quantities of a result: J*, t_f, h(t_f) - h(0), largest altitude loss.
std::array<double, 4> quantities(const TransitionResult& r) {
  return {r.objective_value, r.final_time, r.dh_final, r.dh_max_loss};
}

void expect_matches_re_solves(const TransitionOptions& o) {
  const model::Vehicle v;
  const TransitionResult r = solve_transition(v, o);
  ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
  const std::vector<std::string_view> keys{"m", "CD0"};
  std::vector<std::size_t> parameters;
  for (const std::string_view key : keys) parameters.push_back(parameter_index(key));
  const TransitionSensitivity s = transition_sensitivity(v, o, r, parameters);
  ASSERT_TRUE(s.valid) << "the reference case's active set is stable";
  const std::array<double, 4> y0 = quantities(r);
  const std::array<const char*, 4> names{"d_objective", "d_t_final", "d_dh_final", "d_dh_max_loss"};
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const model::ParameterInfo& info = model::parameter_table()[parameters[k]];
    const double p0 = model::get_file_value(v, info);
    const double h = kStep * std::abs(p0);
    model::Vehicle plus = v, minus = v;
    model::set_file_value(plus, info, p0 + h);
    model::set_file_value(minus, info, p0 - h);
    const TransitionResult a = solve_transition(plus, o, &r.commands), b = solve_transition(minus, o, &r.commands);
    ASSERT_EQ(a.status, TransitionStatus::kConverged) << a.message;
    ASSERT_EQ(b.status, TransitionStatus::kConverged) << b.message;
    const std::array<double, 4> ya = quantities(a), yb = quantities(b);
    const std::array<double, 4> d{s.d_objective[k], s.d_t_final[k], s.d_dh_final[k], s.d_dh_max_loss[k]};
    for (std::size_t q = 0; q < 4; ++q) {
      const double fd = (ya[q] - yb[q]) / (2 * h);
      const double floor = kNormalisedFloor * std::max(std::abs(y0[q]), 1e-3) / std::abs(p0);
      EXPECT_NEAR(d[q], fd, kRelative * std::abs(fd) + floor) << names[q] << " / " << keys[k];
    }
  }
}

TEST(TransitionSensitivity, ForwardMatchesCentralDifferencesOfReSolves) { expect_matches_re_solves(forward_j1()); }

TEST(TransitionSensitivity, BackwardMatchesCentralDifferencesOfReSolves) { expect_matches_re_solves(backward_j1()); }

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
