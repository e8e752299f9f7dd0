// The paper's transition examples in every actuator mode: every converged
// case ends in equilibrium with its realised actuators, the stored commands
// replayed through an independent integrator that clips the thrust command
// to the current limit before the lag end where the result says, a restart
// from the answer does not improve it, and backward J2 lands in its
// low-climb basin, also seeded by its siblings.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <tuple>

#include "../../jobs/src/compute.hpp"
#include "tailsweep/engine/transition.hpp"
#include "tailsweep/engine/trim.hpp"
#include "tailsweep/jobs/spec.hpp"
#include "tailsweep/model/dynamics.hpp"
#include "tailsweep/model/propulsion.hpp"

namespace {

using namespace tailsweep;
using engine::Objective;
using engine::TransitionStatus;
using model::ActuatorMode;

/// Extended state [u, w, q, x, z, theta, T, de]; T, de used in lag mode.
using Ext = std::array<double, 8>;

/// Rates with the thrust command clipped to [0, T_max(-w)] before the lag
/// (ideal and delay: the command acts, clipped by state_rates()).
Ext rates(const model::Vehicle& v, ActuatorMode mode, const Ext& s, double T_cmd, double de_cmd) {
  model::State<double> x;
  for (int i = 0; i < 6; ++i) x[i] = s[i];
  Ext d{};
  if (mode == ActuatorMode::kLag) {
    const double held = std::clamp(T_cmd, 0.0, model::thrust_limit(v, -x[model::kW]));
    const model::State<double> r = model::state_rates(v, x, s[6], s[7]);
    for (int i = 0; i < 6; ++i) d[i] = r[i];
    d[6] = v.w_T * (held - s[6]);
    d[7] = v.w_de * (de_cmd - s[7]);
  } else {
    const model::State<double> r = model::state_rates(v, x, T_cmd, de_cmd);
    for (int i = 0; i < 6; ++i) d[i] = r[i];
  }
  return d;
}

Ext rk4(const model::Vehicle& v, ActuatorMode mode, const Ext& s, double T, double de, double h) {
  const auto add = [](const Ext& a, const Ext& b, double f) {
    Ext o;
    for (int i = 0; i < 8; ++i) o[i] = a[i] + f * b[i];
    return o;
  };
  const Ext k1 = rates(v, mode, s, T, de), k2 = rates(v, mode, add(s, k1, h / 2), T, de),
            k3 = rates(v, mode, add(s, k2, h / 2), T, de), k4 = rates(v, mode, add(s, k3, h), T, de);
  Ext o;
  for (int i = 0; i < 8; ++i) o[i] = s[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return o;
}

/// The stored commands replayed from the stored start: n intervals of
/// N_t RK4 steps (in `delay` mode each interval first runs tau under the
/// previous command, the start actuators before the first).
model::State<double> replay(const model::Vehicle& v, const engine::TransitionOptions& o,
                            const engine::TransitionResult& r) {
  const engine::Trajectory& t = r.trajectory;
  Ext s{};
  for (int i = 0; i < 6; ++i) s[i] = t.state.front()[i];
  s[6] = t.thrust.front();
  s[7] = t.elevon.front();
  const bool delay = o.actuator == ActuatorMode::kDelay;
  const double tau = delay ? v.tau : 0.0;
  const int n = static_cast<int>(r.commands.thrust.size());
  const double h = (r.final_time / n - tau) / o.substeps;
  double T_prev = t.thrust_cmd.front(), de_prev = t.elevon_cmd.front();  // start actuators (delay)
  for (int k = 0; k < n; ++k) {
    if (delay) s = rk4(v, o.actuator, s, T_prev, de_prev, tau);
    for (int i = 0; i < o.substeps; ++i) s = rk4(v, o.actuator, s, r.commands.thrust[k], r.commands.elevon[k], h);
    T_prev = r.commands.thrust[k];
    de_prev = r.commands.elevon[k];
  }
  model::State<double> x;
  for (int i = 0; i < 6; ++i) x[i] = s[i];
  return x;
}

/// The cases tried per example and mode: every one, or the first
/// TAILSWEEP_TEST_PAPER_CASES of them (the sanitizer stage's smaller
/// problem, scripts/sanitizers.sh: the same code on fewer cases).
std::size_t case_limit() {
  const char* limit = std::getenv("TAILSWEEP_TEST_PAPER_CASES");
  return limit ? std::stoul(limit) : std::numeric_limits<std::size_t>::max();
}

bool is_backward(Objective o) {
  return o == Objective::kBackwardJ1 || o == Objective::kBackwardJ2 || o == Objective::kBackwardJ3;
}

class PaperTransitions : public testing::TestWithParam<std::tuple<std::string, ActuatorMode>> {};

TEST_P(PaperTransitions, EndInEquilibriumReplayWithCommandClippingAndDoNotImproveOnRestart) {
  const auto [example, mode] = GetParam();
  const jobs::Spec spec = jobs::load_spec(std::string(TAILSWEEP_SOURCE_DIR) + "/examples/" + example + ".json");
  const model::Vehicle v = spec.base_vehicle;
  int converged = 0;
  std::size_t tried = 0;
  for (std::size_t c = 0; c < spec.transitions.size() && tried < case_limit(); ++c) {
    engine::TransitionOptions o = spec.transitions[c].options;
    // Examples that list several modes: each case once, in the mode under test.
    if (o.actuator != spec.transitions.front().options.actuator) continue;
    ++tried;
    o.actuator = mode;
    SCOPED_TRACE(testing::Message() << example << " case " << c << " " << tailsweep::to_string(o.objective) << " "
                                    << tailsweep::to_string(mode));
    const engine::TransitionResult r = engine::solve_transition(v, o);
    // Replay: every case, converged or not, ends where the result says.
    const model::State<double> end = replay(v, o, r);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(end[i], r.trajectory.state.back()[i], 1e-9 * (1 + std::abs(end[i])));
    const bool reachable = o.objective != Objective::kHoverClimb || o.climb_speed > -15;
    if (!reachable) continue;  // the 15 m/s climb lies beyond the thrust limit (test in transition_test)
    ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
    ++converged;
    // Equilibrium on arrival, recomputed from the stored final state and
    // realised actuators: the 0.5 m/s^2 and 0.1 rad/s^2.
    const model::State<double> a =
        model::state_rates(v, r.trajectory.state.back(), r.trajectory.thrust.back(), r.trajectory.elevon.back());
    EXPECT_LT(std::hypot(a[model::kU], a[model::kW]), 0.5);
    EXPECT_LT(std::abs(a[model::kQ]), 0.1);
    EXPECT_NEAR(r.final_accel, std::hypot(a[model::kU], a[model::kW]), 1e-12);
    // The realised thrust is the target trim's: hover for the backward
    // objectives, the level-flight trim for forward J1 and J2, to within
    // the thrust that the accepted acceleration stands for (m a).
    const double thrust_tolerance = v.m * o.equilibrium_accel;
    if (is_backward(o.objective)) {
      EXPECT_NEAR(r.trajectory.thrust.back(), engine::trim_point(v, 0, 0, engine::TrimOptions{}).thrust,
                  thrust_tolerance);
    }
    if (o.objective == Objective::kForwardJ1 || o.objective == Objective::kForwardJ2) {
      const engine::TrimPoint level = engine::trim_point(v, o.final_airspeed, r.target[model::kTheta], engine::TrimOptions{});
      ASSERT_EQ(level.status, engine::TrimStatus::kTrimmed);
      EXPECT_NEAR(r.trajectory.thrust.back(), level.thrust, thrust_tolerance);
    }
    // A restart from the answer gains less than 0.1 %.
    if (mode == ActuatorMode::kLag) {
      engine::TransitionOptions once = o;
      once.starts = 1;
      const engine::TransitionResult again = engine::solve_transition(v, once, &r.commands);
      EXPECT_GT(again.objective_value, (1 - 1e-3) * r.objective_value);
    }
  }
  EXPECT_GT(converged, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Examples, PaperTransitions,
    testing::Combine(testing::Values(std::string("paper-forward"), std::string("paper-backward"),
                                     std::string("paper-hover")),
                     testing::Values(ActuatorMode::kLag, ActuatorMode::kIdeal, ActuatorMode::kDelay)),
    [](const auto& info) {
      std::string name = std::string(std::get<0>(info.param)) + "_" +
                         std::string(tailsweep::to_string(std::get<1>(info.param)));
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name;
    });

TEST(PaperTransitions, BackwardJ2ClimbsLessThanAThirdOfBackwardJ1) {
  // As a run computes them: the example's seed group, each objective also
  // re-solved from the others' answers (J1's climb-out among them).
  const jobs::Spec spec = jobs::load_spec(std::string(TAILSWEEP_SOURCE_DIR) + "/examples/paper-backward.json");
  const jobs::JobList list(spec);
  ASSERT_EQ(list.groups().size(), 1u);
  const std::vector<outputs::TransitionCase> cases =
      jobs::internal::compute_group(spec, list, {spec.base_vehicle}, 0);
  double dh_j1 = 0, dh_j2 = 0;
  for (const outputs::TransitionCase& c : cases) {
    const engine::TransitionResult& r = c.result;
    ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
    EXPECT_EQ(r.starts_tried, spec.transitions.front().options.starts + 2);  // its own and two siblings
    if (c.objective == Objective::kBackwardJ1) dh_j1 = r.dh_final;
    if (c.objective == Objective::kBackwardJ2) dh_j2 = r.dh_final;
  }
  EXPECT_LT(std::abs(dh_j2), std::abs(dh_j1) / 3);
}

}  // namespace
