// The objective table: each row's final state and pitch hold are what the
// transition set-up and the option checks do.
#include "tailsweep/engine/objectives.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "tailsweep/engine/transition.hpp"

namespace tailsweep::engine {
namespace {

TEST(Objectives, TargetStatesFollowTheFinalStateOfTheRow) {
  const model::Vehicle v;
  for (const ObjectiveInfo& info : kObjectives) {
    SCOPED_TRACE(std::string(info.name));
    TransitionOptions o;
    o.objective = info.objective;
    o.initial = info.default_initial;
    o.initial[model::kZ] = -3.0;  // start 3 m up: the target altitude is relative to it
    const TransitionSetup s = transition_setup(v, o);
    const double speed = std::hypot(s.target[model::kU], s.target[model::kW]);
    switch (info.final_state) {
      case FinalState::kLevelFlight:
      case FinalState::kLevelFlightAtAltitude:
        EXPECT_NEAR(speed, o.final_airspeed, 1e-9 * o.final_airspeed);
        EXPECT_LT(s.target[model::kTheta], model::deg_to_rad(-45));  // nose forward
        break;
      case FinalState::kHover:
        EXPECT_EQ(speed, 0.0);
        EXPECT_EQ(s.target[model::kTheta], 0.0);
        break;
      case FinalState::kVerticalClimb:
        EXPECT_EQ(s.target[model::kW], o.climb_speed);
        EXPECT_EQ(s.target[model::kU], 0.0);
        break;
    }
    const double z = info.final_state == FinalState::kLevelFlightAtAltitude ? -3.0 - o.altitude_gain : -3.0;
    EXPECT_EQ(s.target[model::kZ], z);
    EXPECT_EQ(s.guess.final_time, info.guess_time);
  }
}

TEST(Objectives, OnlyRowsThatHoldPitchRejectAStartBeyondTheHoverBound) {
  for (const ObjectiveInfo& info : kObjectives) {
    SCOPED_TRACE(std::string(info.name));
    TransitionOptions o;
    o.objective = info.objective;
    o.pitch_max = 0.5;
    o.initial[model::kTheta] = 2 * o.hover_pitch_limit;  // inside the path bounds, outside the hover bound
    ASSERT_LT(o.initial[model::kTheta], o.pitch_max);
    EXPECT_EQ(o.validate().find("hover-climb bound") != std::string::npos, info.hold_pitch) << o.validate();
  }
}

TEST(Objectives, NamesAreTheEnumNamesAndTargetsHaveUnits) {
  for (const ObjectiveInfo& info : kObjectives) {
    EXPECT_EQ(to_string(info.objective), info.name);
    EXPECT_EQ(parse_enum<Objective>(info.name), info.objective);
    EXPECT_EQ(info.target_units == "1", info.target == TargetKind::kNone) << info.name;
  }
}

}  // namespace
}  // namespace tailsweep::engine
