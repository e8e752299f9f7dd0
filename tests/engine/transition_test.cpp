// Transition optimisation: exact gradients, integration accuracy, bounds,
// targets and the paper's qualitative findings, failure handling.
#include "tailsweep/engine/transition.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "../../engine/src/transition_problem.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::deg_to_rad;

TransitionOptions options(Objective o, model::ActuatorMode m = model::ActuatorMode::kLag) {
  TransitionOptions t;
  t.objective = o;
  t.actuator = m;
  if (o == Objective::kBackwardJ1 || o == Objective::kBackwardJ2 || o == Objective::kBackwardJ3)
    t.initial = {0, -15, 0, 0, 0, deg_to_rad(-85)};
  return t;
}

/// Largest |h(t) - h(0)| along a trajectory, m.
double max_altitude_change(const TransitionResult& r) {
  double m = 0;
  for (const auto& s : r.trajectory.state) m = std::max(m, std::abs(s[model::kZ] - r.trajectory.state[0][model::kZ]));
  return m;
}

TEST(Transition, GradientsMatchCentralDifferencesAtRandomPoints) {
  const model::Vehicle v;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  for (model::ActuatorMode mode : {model::ActuatorMode::kIdeal, model::ActuatorMode::kLag, model::ActuatorMode::kDelay}) {
    SCOPED_TRACE(std::string(to_string(mode)));
    TransitionOptions o = options(Objective::kForwardJ2, mode);
    o.intervals = 8;
    const internal::Problem p(v, o, transition_setup(v, o));
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<double> x(p.layout.size());
      for (int k = 0; k < p.layout.n; ++k) {
        x[k] = -0.8 + 1.6 * U(rng);
        x[p.layout.n + k] = 0.3 + 0.4 * U(rng);
      }
      x.back() = 1.0 + U(rng);
      internal::Evaluation e, ep, em;
      internal::evaluate(p, x, true, e);
      ASSERT_TRUE(e.finite);
      // h = 1e-6 on O(1) scaled variables: truncation ~ h^2 f''' and
      // round-off ~ 1e-16 |f| / h stay below the 1e-6 relative tolerance.
      const double h = 1e-6;
      for (std::size_t i = 0; i < x.size(); ++i) {
        std::vector<double> xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        internal::evaluate(p, xp, false, ep);
        internal::evaluate(p, xm, false, em);
        const double fd = (ep.cost - em.cost) / (2 * h);
        EXPECT_NEAR(e.cost_grad[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "d cost / d x" << i;
        for (std::size_t t = 0; t < e.terminal.size(); ++t) {
          const double fdt = (ep.terminal[t] - em.terminal[t]) / (2 * h);
          EXPECT_NEAR(e.terminal_jac[t * x.size() + i], fdt, 1e-6 * std::max(1.0, std::abs(fdt)))
              << "terminal residual " << t << " / x" << i;
        }
        for (int c = 0; c < p.constraint_count(); c += 7) {
          const double fdc = (ep.constraints[c] - em.constraints[c]) / (2 * h);
          EXPECT_NEAR(e.constraint_jac[c * x.size() + i], fdc, 1e-6 * std::max(1.0, std::abs(fdc)))
              << "constraint " << c << " / x" << i;
        }
      }
    }
  }
}

TEST(Transition, ForwardJ1ReachesItsLevelFlightTrimWithinTheBounds) {
  const model::Vehicle v;
  const TransitionOptions o = options(Objective::kForwardJ1);
  const TransitionResult r = solve_transition(v, o);
  ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
  EXPECT_TRUE(r.feasible);
  EXPECT_LT(r.final_error, o.target_tolerance);
  // The target is level flight: flight-path angle theta + 90 deg - alpha = 0.
  const double alpha = std::atan2(r.target[model::kU], -r.target[model::kW]);
  EXPECT_NEAR(r.target[model::kTheta] + deg_to_rad(90) - alpha, 0.0, 1e-9);
  EXPECT_NEAR(std::hypot(r.target[model::kU], r.target[model::kW]), o.final_airspeed, 1e-9);
  for (std::size_t i = 0; i < r.trajectory.time.size(); ++i) {
    EXPECT_GE(r.trajectory.state[i][model::kTheta], o.pitch_min - 1e-6);
    EXPECT_LE(r.trajectory.state[i][model::kTheta], o.pitch_max + 1e-6);
    EXPECT_LE(r.trajectory.thrust[i], r.trajectory.thrust_limit[i] + 1e-12);
    EXPECT_GE(r.trajectory.thrust[i], 0.0);
    EXPECT_LE(std::abs(r.trajectory.elevon[i]), deg_to_rad(25) + 1e-12);
  }
  for (double de : r.commands.elevon) EXPECT_LE(std::abs(de), deg_to_rad(25) + 1e-12);
  EXPECT_EQ(r.trajectory.time.size(), static_cast<std::size_t>(o.intervals * o.substeps + 1));
  EXPECT_NEAR(r.trajectory.time.back(), r.final_time, 1e-12);
}

TEST(Transition, HalvingTheStepChangesTheFinalTimeByLessThanHalfAPercent) {
  const model::Vehicle v;
  for (Objective ob : {Objective::kForwardJ1, Objective::kHoverClimb}) {
    SCOPED_TRACE(std::string(to_string(ob)));
    TransitionOptions o = options(ob);
    const TransitionResult coarse = solve_transition(v, o);
    ASSERT_EQ(coarse.status, TransitionStatus::kConverged) << coarse.message;
    o.substeps *= 2;
    const TransitionResult fine = solve_transition(v, o, &coarse.commands);  // same local minimum
    ASSERT_EQ(fine.status, TransitionStatus::kConverged) << fine.message;
    EXPECT_LT(std::abs(fine.final_time - coarse.final_time), 0.005 * fine.final_time);
  }
}

TEST(Transition, BackwardJ1EndsInHover) {
  const model::Vehicle v;
  const TransitionOptions o = options(Objective::kBackwardJ1);
  const TransitionResult r = solve_transition(v, o);
  ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
  const auto& s = r.trajectory.state.back();
  EXPECT_LT(std::hypot(s[model::kU], s[model::kW]), o.target_tolerance);
  EXPECT_LT(std::abs(s[model::kTheta]), o.target_tolerance);
  EXPECT_TRUE(r.feasible);
}

TEST(Transition, HoverClimbTakesLongerWithActuatorLag) {
  // The lag delays the thrust rise at the start, so the 8 m/s climb is no
  // faster with it (the ideal case also starts from the lag's answer). At
  // 12 m/s, near the largest climb speed, this does not hold: arriving in
  // equilibrium forces the ideal mode's whole last interval to the
  // steady-climb thrust, while a lag reaches it from a different last
  // command; both still end in the steady climb.
  const model::Vehicle v;
  for (double climb : {-8.0, -12.0}) {
    SCOPED_TRACE(climb);
    TransitionOptions o = options(Objective::kHoverClimb);
    o.climb_speed = climb;
    const TransitionResult lag = solve_transition(v, o);
    o.actuator = model::ActuatorMode::kIdeal;
    const TransitionResult ideal = solve_transition(v, o, &lag.commands);
    ASSERT_EQ(lag.status, TransitionStatus::kConverged) << lag.message;
    ASSERT_EQ(ideal.status, TransitionStatus::kConverged) << ideal.message;
    if (climb == -8.0) {
      EXPECT_GE(lag.final_time, ideal.final_time);
    }
    for (const auto& s : lag.trajectory.state) EXPECT_LE(std::abs(s[model::kTheta]), o.hover_pitch_limit + 1e-6);
    // Arrival in the steady climb: the final thrust balances weight and
    // drag, so it lies above the hover thrust m g.
    for (const TransitionResult* r : {&lag, &ideal}) EXPECT_GT(r->trajectory.thrust.back(), v.m * model::kGravity);
  }
}

TEST(Transition, ClimbToFifteenMetresPerSecondIsReportedAsNotReached) {
  // The static envelope's climb limit is about 12.3 m/s at theta = 0.
  const model::Vehicle v;
  TransitionOptions o = options(Objective::kHoverClimb);
  o.climb_speed = -15;
  const TransitionResult r = solve_transition(v, o);
  EXPECT_NE(r.status, TransitionStatus::kConverged);
  EXPECT_GT(r.final_error, o.target_tolerance);
  EXPECT_NE(r.message.find("target not reached"), std::string::npos) << r.message;
}

TEST(Transition, ANearMissOfTheTargetIsSolvedAgainUntilItArrivesWithoutPitchRate) {
  // Forward J3 from a tail-first descent: with the default weights the
  // penalty trades a pitch rate of 0.08 rad/s at t_f (still rotating) for
  // flight time; the raised terminal weights reach the target trim.
  const model::Vehicle v;
  TransitionOptions o = options(Objective::kForwardJ3);
  o.initial = {-5, 0, 0, 0, 0, 0};
  const TransitionResult r = solve_transition(v, o);
  ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
  EXPECT_LE(r.final_error, o.target_tolerance);
  EXPECT_LE(std::abs(r.trajectory.state.back()[model::kQ] - r.target[model::kQ]), o.target_tolerance);
  EXPECT_NEAR(r.dh_final, o.altitude_gain, o.target_tolerance);
  // Its objective value is J under the objective's own weights, not the raised ones.
  const internal::Problem own(v, o, transition_setup(v, o));
  internal::Evaluation e;
  internal::evaluate(own, own.pack(r.commands), false, e);
  EXPECT_NEAR(r.objective_value, e.cost, 1e-12 * e.cost);
  TransitionOptions raised = o;
  ObjectiveWeights w = default_weights(o.objective);
  for (double& t : w.terminal) t *= 10;
  raised.weights = w;
  const internal::Problem high(v, raised, transition_setup(v, raised));
  internal::Evaluation eh;
  internal::evaluate(high, high.pack(r.commands), false, eh);
  EXPECT_GT(eh.cost, e.cost);
}

TEST(Transition, AltitudePenaltyReducesTheAltitudeChange) {
  const model::Vehicle v;
  const TransitionResult j1 = solve_transition(v, options(Objective::kForwardJ1));
  const TransitionResult j2 = solve_transition(v, options(Objective::kForwardJ2));
  ASSERT_EQ(j1.status, TransitionStatus::kConverged) << j1.message;
  ASSERT_EQ(j2.status, TransitionStatus::kConverged) << j2.message;
  EXPECT_LT(max_altitude_change(j2), max_altitude_change(j1));
  EXPECT_GE(j2.final_time, j1.final_time - 1e-3);  // the penalty costs time, it saves none
}

TEST(Transition, ForwardFlightAcceleratesBetweenLevelFlightTrims) {
  const model::Vehicle v;
  TransitionOptions o = options(Objective::kForwardJ1);
  o.initial = transition_setup(v, o).target;  // level flight at 12 m/s
  o.objective = Objective::kForwardFlight;
  o.final_airspeed = 20;
  const TransitionResult r = solve_transition(v, o);
  ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
  EXPECT_NEAR(r.trajectory.airspeed.back(), 20.0, o.target_tolerance);
  EXPECT_NEAR(r.trajectory.airspeed.front(), 12.0, 1e-9);
  // Faster level flight needs less incidence: the pitch falls towards -90 deg.
  EXPECT_LT(r.trajectory.state.back()[model::kTheta], r.trajectory.state.front()[model::kTheta]);
}

TEST(Transition, TheLogBarrierKeepsTheHoverClimbInsideItsPitchBound) {
  const model::Vehicle v;
  TransitionOptions o = options(Objective::kHoverClimb);
  o.climb_speed = -8;
  o.barrier = true;
  const TransitionResult r = solve_transition(v, o);
  ASSERT_EQ(r.status, TransitionStatus::kConverged) << r.message;
  EXPECT_TRUE(r.feasible);
  // The barrier only adds cost near the bound: the answer is no faster
  // than with the bound as a constraint.
  o.barrier = false;
  const TransitionResult constrained = solve_transition(v, o);
  ASSERT_EQ(constrained.status, TransitionStatus::kConverged) << constrained.message;
  EXPECT_GE(r.final_time, constrained.final_time - 1e-3);
}

TEST(Transition, ATimeLimitStopsTheJobWithAStatus) {
  const model::Vehicle v;
  TransitionOptions o = options(Objective::kForwardJ1);
  o.time_limit_s = 1e-3;
  const TransitionResult r = solve_transition(v, o);
  EXPECT_EQ(r.status, TransitionStatus::kTimeLimit);
  EXPECT_NE(r.message.find("wall-time limit"), std::string::npos);
  EXPECT_LT(r.wall_s, 1.0);
}

TEST(Transition, ATimeLimitNeverChangesAConvergedAnswer) {
  // Limits from far below to about the unlimited wall time cut the coarse
  // first solve or the fine one at machine-dependent moments: each case
  // must then end time_limit, never converged with another answer.
  const model::Vehicle v;
  const TransitionOptions o = options(Objective::kForwardJ1);
  const TransitionResult reference = solve_transition(v, o);
  ASSERT_EQ(reference.status, TransitionStatus::kConverged);
  for (double fraction = 0.05; fraction < 1.2; fraction *= 1.35) {
    TransitionOptions limited = o;
    limited.time_limit_s = fraction * reference.wall_s;
    const TransitionResult r = solve_transition(v, limited);
    SCOPED_TRACE("time limit " + std::to_string(limited.time_limit_s) + " s");
    if (r.status == TransitionStatus::kTimeLimit) continue;
    ASSERT_EQ(r.status, TransitionStatus::kConverged);
    EXPECT_EQ(r.commands.elevon, reference.commands.elevon);
    EXPECT_EQ(r.commands.thrust, reference.commands.thrust);
    EXPECT_EQ(r.final_time, reference.final_time);
  }
}

TEST(Transition, ASeededReSolveKeepsTheBetterAnswerAndCountsItsStarts) {
  // Forward J2 from one start, seeded by forward J1's answer on another
  // interval count (resampled): never worse than its own answer, and the
  // counts add up; its own answer as the seed cannot win (ties keep it).
  const model::Vehicle v;
  TransitionOptions o = options(Objective::kForwardJ2);
  o.intervals = 8;
  o.starts = 1;
  TransitionOptions sibling = options(Objective::kForwardJ1);
  sibling.intervals = 6;
  sibling.starts = 1;
  const TransitionResult own = solve_transition(v, o);
  const TransitionResult j1 = solve_transition(v, sibling);
  ASSERT_EQ(own.status, TransitionStatus::kConverged) << own.message;
  ASSERT_EQ(j1.status, TransitionStatus::kConverged) << j1.message;
  const std::vector<WarmStart> warm{{StartKind::kSibling, j1.commands}};
  const TransitionSetup setup = transition_setup(v, o);
  const TransitionResult seeded = improve_transition(v, o, setup, own, warm);
  ASSERT_EQ(seeded.status, TransitionStatus::kConverged) << seeded.message;
  EXPECT_LE(seeded.objective_value, own.objective_value);
  EXPECT_EQ(seeded.commands.elevon.size(), 8u);
  EXPECT_EQ(seeded.starts_tried, own.starts_tried + 1);
  EXPECT_GT(seeded.iterations, own.iterations);
  EXPECT_GE(seeded.wall_s, own.wall_s);
  EXPECT_TRUE(seeded.best_start == StartKind::kSibling || seeded.best_start == own.best_start);
  if (seeded.best_start != StartKind::kSibling) {
    EXPECT_EQ(seeded.commands.thrust, own.commands.thrust);
  }
  // An answer cut short or failed is returned as it is: nothing builds on it.
  TransitionResult cut = own;
  cut.status = TransitionStatus::kTimeLimit;
  const TransitionResult kept = improve_transition(v, o, setup, cut, warm);
  EXPECT_EQ(kept.status, TransitionStatus::kTimeLimit);
  EXPECT_EQ(kept.starts_tried, own.starts_tried);
}

TEST(Transition, AnImpossibleCaseFailsWithAMessage) {
  // Far too little thrust to leave hover: the forward target cannot be met.
  model::Vehicle v;
  v.T_cap = 2.0;
  v.T_static = 2.5;
  const TransitionResult r = solve_transition(v, options(Objective::kForwardJ1));
  EXPECT_NE(r.status, TransitionStatus::kConverged);
  EXPECT_FALSE(r.message.empty());
}

TEST(TransitionOptions, RejectsBadInputNamingTheOption) {
  TransitionOptions o;
  EXPECT_EQ(o.validate(), "");
  o.intervals = 0;
  EXPECT_NE(o.validate().find("transition.intervals = 0"), std::string::npos);
  o = {};
  o.initial[model::kTheta] = deg_to_rad(30);
  EXPECT_NE(o.validate().find("outside the path bounds"), std::string::npos);
  o = {};
  ObjectiveWeights w = default_weights(o.objective);
  w.time = -1;
  o.weights = w;
  EXPECT_NE(o.validate().find("transition.weights.time = -1"), std::string::npos);
  EXPECT_EQ(solve_transition(model::Vehicle{}, o).status, TransitionStatus::kError);
}

}  // namespace
}  // namespace tailsweep::engine
