// Spec parsing: grids, design axes and every rejection naming its key.
#include "tailsweep/jobs/spec.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "tailsweep/jobs/job_list.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::jobs {
namespace {

using Json = nlohmann::ordered_json;

Json minimal() {
  return Json::parse(R"({"axes": {"airspeed": [0, 5, 10], "pitch": {"start": -90, "stop": 0, "num": 4}}})");
}

std::string rejection(const Json& j, SpecOptions o = {}) {
  try {
    parse_spec(j, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Spec, ExpandsListsAndRangesWithDegreesAtTheEdge) {
  const Spec s = parse_spec(minimal());
  EXPECT_EQ(s.airspeed_mps, (std::vector<double>{0, 5, 10}));
  ASSERT_EQ(s.pitch_rad.size(), 4u);
  EXPECT_DOUBLE_EQ(s.pitch_rad.front(), model::deg_to_rad(-90));
  EXPECT_DOUBLE_EQ(s.pitch_rad[1], model::deg_to_rad(-60));
  EXPECT_EQ(s.point_count(), 12u);
  EXPECT_EQ(s.trim.method, engine::TrimMethod::kFast);
}

TEST(Spec, DesignAxesFormAProductWithTheFirstAxisSlowest) {
  Json j = minimal();
  j["axes"]["m"] = {0.8, 1.0};
  j["axes"]["CDa"] = {{"start", 0.1}, {"stop", 0.3}, {"step", 0.1}};
  j["vehicle"] = {{"Cmq", -6}};
  const Spec s = parse_spec(j);
  ASSERT_EQ(s.design_count(), 6u);
  EXPECT_DOUBLE_EQ(s.design_vehicle(0).m, 0.8);
  EXPECT_DOUBLE_EQ(s.design_vehicle(2).CDa, 0.3);
  EXPECT_DOUBLE_EQ(s.design_vehicle(3).m, 1.0);
  EXPECT_NEAR(s.design_vehicle(4).CDa, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(s.design_vehicle(5).Cmq, -6);
}

TEST(Spec, OneAtATimeVariesEachParameterAloneAroundTheBaseVehicle) {
  Json j = minimal();
  j["combine"] = "one_at_a_time";
  j["axes"]["m"] = {0.65, 1.09};
  j["axes"]["Cmq"] = {-10, -6};
  const Spec s = parse_spec(j);
  ASSERT_EQ(s.design_count(), 5u);
  const model::Vehicle base;
  EXPECT_DOUBLE_EQ(s.design_vehicle(0).m, base.m);
  EXPECT_DOUBLE_EQ(s.design_vehicle(0).Cmq, base.Cmq);
  EXPECT_DOUBLE_EQ(s.design_vehicle(2).m, 1.09);
  EXPECT_DOUBLE_EQ(s.design_vehicle(2).Cmq, base.Cmq);
  EXPECT_DOUBLE_EQ(s.design_vehicle(3).m, base.m);
  EXPECT_DOUBLE_EQ(s.design_vehicle(3).Cmq, -10);
  EXPECT_DOUBLE_EQ(s.design_value(0, 4), base.m);  // the file's design table shows the baseline
}

TEST(Spec, ZippedAxesVaryTogetherAndMustMatchInLength) {
  Json j = minimal();
  j["combine"] = "zip";
  j["axes"]["m"] = {0.8, 0.9, 1.0};
  j["axes"]["T_cap"] = {5.0, 5.5, 6.0};
  const Spec s = parse_spec(j);
  ASSERT_EQ(s.design_count(), 3u);
  EXPECT_DOUBLE_EQ(s.design_vehicle(1).m, 0.9);
  EXPECT_DOUBLE_EQ(s.design_vehicle(1).T_cap, 5.5);
  j["axes"]["T_cap"] = {5.0, 5.5};
  EXPECT_NE(rejection(j).find("spec: axes.T_cap: 2 values, but zipped axes need equal lengths (axes.m has 3)"),
            std::string::npos)
      << rejection(j);
  j["combine"] = "random";
  EXPECT_NE(rejection(j).find("spec: combine: \"random\": accepted"), std::string::npos);
}

TEST(Spec, GridSensitivitiesNeedParametersAndAFullStaticGrid) {
  Json j = minimal();
  j["sensitivities"] = Json::parse(R"({"parameters": ["m", "S"], "grid": true})");
  const Spec s = parse_spec(j);
  EXPECT_EQ(s.sensitivity_parameters.size(), 2u);
  EXPECT_TRUE(s.sensitivity_grid);
  j["boundary_only"] = true;
  EXPECT_NE(rejection(j).find("spec: sensitivities.grid: true needs the static grid of a full run"), std::string::npos)
      << rejection(j);
  j.erase("boundary_only");
  j["sensitivities"] = Json::parse(R"({"parameters": false, "grid": true})");
  EXPECT_NE(rejection(j).find("spec: sensitivities.grid: true needs parameters"), std::string::npos) << rejection(j);
  j["sensitivities"] = Json::parse(R"({"parameters": ["mass"]})");
  EXPECT_NE(rejection(j).find("spec: sensitivities.parameters[0]: \"mass\" is not a vehicle parameter"),
            std::string::npos)
      << rejection(j);
  j["sensitivities"] = Json::parse(R"({"parameters": true, "grids": true})");
  EXPECT_NE(rejection(j).find("sensitivities"), std::string::npos) << rejection(j);
  EXPECT_EQ(rejection(j).find("(accepted)"), std::string::npos);
}

TEST(Spec, LatinHypercubePutsOneDesignInEveryStratumOfEveryRange) {
  Json j = minimal();
  j["sampling"] = Json::parse(R"({"method": "latin_hypercube", "samples": 10, "ranges": {"m": [0.7, 1.0], "CDa": [0.1, 0.2]}})");
  const Spec s = parse_spec(j);
  ASSERT_EQ(s.design_count(), 10u);
  for (std::size_t k = 0; k < 2; ++k) {
    const double lo = k == 0 ? 0.7 : 0.1, hi = k == 0 ? 1.0 : 0.2;
    std::vector<int> hits(10, 0);
    for (std::size_t d = 0; d < 10; ++d) {
      const double x = s.design_value(k, d);
      ASSERT_GE(x, lo);
      ASSERT_LT(x, hi);
      ++hits[static_cast<int>((x - lo) / (hi - lo) * 10)];
    }
    EXPECT_EQ(hits, std::vector<int>(10, 1));
  }
  EXPECT_DOUBLE_EQ(parse_spec(j).design_value(0, 3), s.design_value(0, 3));  // reproducible from the seed
  j["seed"] = 2;
  EXPECT_NE(parse_spec(j).design_value(0, 3), s.design_value(0, 3));
  j["sampling"]["ranges"]["m"] = {0.0, 1.0};
  EXPECT_NE(rejection(j).find("spec: sampling.ranges.m = 0: mass must be in (0, inf) kg"), std::string::npos)
      << rejection(j);
  j["sampling"]["method"] = "halton";
  EXPECT_NE(rejection(j).find("spec: sampling.method: \"halton\": accepted: \"latin_hypercube\", \"sobol\""),
            std::string::npos)
      << rejection(j);
}

TEST(Spec, ScrambledSobolDesignsFormADigitalNet) {
  Json j = minimal();
  j["sampling"] = Json::parse(R"({"method": "sobol", "samples": 16,
      "ranges": {"m": [0, 1], "CDa": [0, 1], "CLa": [1, 2], "Cmq": [-2, -1], "D": [1, 2]}})");
  j["sampling"]["ranges"]["m"] = {0.5, 1.5};
  const Spec s = parse_spec(j);
  ASSERT_EQ(s.design_count(), 16u);
  const double lo[5] = {0.5, 0, 1, -2, 1};
  const auto u = [&](std::size_t k, std::size_t d) { return s.design_value(k, d) - lo[k]; };  // in [0, 1)
  // Every dimension puts one point in each sixteenth ...
  for (std::size_t k = 0; k < 5; ++k) {
    std::vector<int> hits(16, 0);
    for (std::size_t d = 0; d < 16; ++d) ++hits[static_cast<int>(u(k, d) * 16)];
    EXPECT_EQ(hits, std::vector<int>(16, 1)) << "dimension " << k;
  }
  // ... and the first two every elementary box of area 1/16 (a (0, 4, 2)-net).
  for (int bx = 0; bx <= 4; ++bx) {
    const int nx = 1 << bx, ny = 16 / nx;
    std::vector<int> hits(16, 0);
    for (std::size_t d = 0; d < 16; ++d)
      ++hits[static_cast<int>(u(0, d) * nx) * ny + static_cast<int>(u(1, d) * ny)];
    EXPECT_EQ(hits, std::vector<int>(16, 1)) << nx << " x " << ny << " boxes";
  }
}

TEST(Spec, VehicleFileResolvesBesideTheSpecAndTakesOverrides) {
  const auto dir = std::filesystem::temp_directory_path() / ("tailsweep_spec_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "v.json") << R"({"m": 1.2, "T_cap": 5.0})";
  Json j = minimal();
  j["vehicle"] = {{"file", "v.json"}, {"T_cap", 5.5}};
  std::ofstream(dir / "spec.json") << j.dump();
  const Spec s = load_spec(dir / "spec.json");
  EXPECT_DOUBLE_EQ(s.base_vehicle.m, 1.2);
  EXPECT_DOUBLE_EQ(s.base_vehicle.T_cap, 5.5);
}

TEST(Spec, RejectsBadSpecsNamingTheKey) {
  struct Case {
    std::string patch;  // JSON merge patch on the minimal spec
    std::string must_contain;
  };
  const Case cases[] = {
      {R"({"sed": 3})", "spec: sed: unknown key (did you mean 'seed'?)"},
      {R"({"seed": -1})", "spec: seed: -1: must be an integer >= 0"},
      {R"({"title": 5})", "spec: title: must be a string"},
      {R"({"axes": {"airspeed": []}})", "spec: axes.airspeed: empty axis"},
      {R"({"axes": {"airspeed": "fast"}})", "spec: axes.airspeed: must be a list"},
      {R"({"axes": {"pitch": {"start": 0, "stop": 1, "num": 0}}})", "spec: axes.pitch.num: 0: must be an integer >= 1"},
      {R"({"axes": {"pitch": {"start": 0, "stop": 1, "num": 2.5}}})", "spec: axes.pitch.num: 2.5 is not an integer"},
      {R"({"axes": {"pitch": {"start": 0, "stop": 1, "nm": 3}}})", "spec: axes.pitch.nm: unknown key (did you mean 'num'?)"},
      {R"({"axes": {"pitch": {"start": null, "stop": 1, "num": 3}}})", "spec: axes.pitch.start: missing"},
      {R"({"axes": {"airspeed": [5, 3]}})", "spec: axes.airspeed: values must be strictly increasing"},
      {R"({"axes": {"airspeed": [-1, 3]}})", "spec: axes.airspeed: airspeeds must be >= 0"},
      {R"({"axes": {"airspeed": [1, "x"]}})", "spec: axes.airspeed[1]: \"x\" is not a number"},
      {R"({"axes": {"mass": [1]}})", "spec: axes.mass: unknown key"},
      {R"({"axes": {"m": [-1, 0.5]}})", "spec: axes.m = -1: mass must be in (0, inf) kg"},
      {R"({"axes": {"f_in": [1.2]}})", "spec: axes.f_in = 1.2"},
      {R"({"vehicle": {"m": 0}})", "spec: vehicle.m = 0: mass must be in (0, inf) kg"},
      {R"({"vehicle": {"fin": 0.3}})", "spec: vehicle.fin: unknown vehicle parameter"},
      {R"({"vehicle": {"file": "/nonexistent.json"}})", "spec: vehicle.file: cannot open"},
      {R"({"trim": {"method": "genetic"}})", "spec: trim.method: \"genetic\": must be \"fast\" or \"paper\""},
      {R"({"trim": {"max_tries": 0}})", "spec: trim.max_tries = 0: must be in [1, 1000]"},
      {R"({"trim": {"maxtries": 3}})", "spec: trim.maxtries: unknown key (did you mean 'max_tries'?)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.patch);
    Json j = minimal();
    j.merge_patch(Json::parse(c.patch));
    const std::string msg = rejection(j);
    EXPECT_NE(msg.find(c.must_contain), std::string::npos) << msg;
  }
  EXPECT_NE(rejection(Json::parse(R"({"axes": {"pitch": [0]}})")).find("spec: axes.airspeed: missing"),
            std::string::npos);
}

TEST(Spec, TransitionGroupsMultiplyOutIntoCases) {
  const Spec s = parse_spec(Json::parse(R"({"transitions": [
      {"objective": ["forward_J1", "forward_J2"], "actuator": ["lag", "ideal"], "initial": [0, 0, 0, 0, 0, 0]},
      {"objective": "hover_climb", "climb_speed": [-8, -12, -15]},
      {"objective": "backward_J1", "intervals": 12, "weights": {"time": 0.5}}]})"));
  EXPECT_FALSE(s.has_static());
  ASSERT_EQ(s.transitions.size(), 4u + 3u + 1u);
  EXPECT_EQ(s.transitions[1].options.actuator, model::ActuatorMode::kIdeal);
  EXPECT_EQ(s.transitions[2].options.objective, engine::Objective::kForwardJ2);
  EXPECT_DOUBLE_EQ(s.transitions[5].target_value, -12);
  const auto& back = s.transitions[7].options;
  EXPECT_EQ(back.intervals, 12);
  EXPECT_DOUBLE_EQ(back.initial[model::kW], -15);  // the paper's backward start by default
  EXPECT_DOUBLE_EQ(back.initial[model::kTheta], model::deg_to_rad(-85));
  ASSERT_TRUE(back.weights.has_value());
  EXPECT_DOUBLE_EQ(back.weights->time, 0.5);
  EXPECT_DOUBLE_EQ(back.weights->smoothness, engine::default_weights(engine::Objective::kBackwardJ1).smoothness);
  EXPECT_EQ(s.transition_count(), 8u);
}

TEST(Spec, InitialStateComponentAxesMultiplyTheStarts) {
  const Spec s = parse_spec(Json::parse(R"({"transitions": [
      {"objective": "backward_J1", "u0": [-5, 0, 5], "w0": [-20, -15, -10]}]})"));
  ASSERT_EQ(s.transitions.size(), 9u);
  EXPECT_DOUBLE_EQ(s.transitions[0].options.initial[model::kU], -5);
  EXPECT_DOUBLE_EQ(s.transitions[0].options.initial[model::kW], -20);
  EXPECT_DOUBLE_EQ(s.transitions[5].options.initial[model::kW], -10);
  EXPECT_DOUBLE_EQ(s.transitions[8].options.initial[model::kTheta], model::deg_to_rad(-85));  // the default start's
}

TEST(Spec, SeedGroupsLinkSiblingObjectivesAndNeighbouringInitialStates) {
  // Forward J1 and J2 (siblings) and the hover climb (another direction)
  // over a 3 x 2 grid of (u0, w0); the second group is its own seed group.
  const Spec s = parse_spec(Json::parse(R"({"transitions": [
      {"objective": ["forward_J1", "forward_J2", "hover_climb"], "u0": [-2, 0, 2], "w0": [0, 1]},
      {"objective": "forward_J1", "u0": [0, 1], "seeding": "none"}]})"));
  ASSERT_EQ(s.transitions.size(), 3u * 6 + 2);
  const auto& t = s.transitions;
  for (std::size_t k = 0; k < 18; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(t[k].seed_group, 0u);
    EXPECT_EQ(t[k].seeding, Seeding::kSiblingsNeighbours);
    const std::size_t objective = k / 6, state = k % 6, u = state / 2, w = state % 2;
    // Siblings: the other forward objective from the same start; none for the climb.
    if (objective < 2) EXPECT_EQ(t[k].siblings, (std::vector<std::size_t>{(1 - objective) * 6 + state}));
    else EXPECT_TRUE(t[k].siblings.empty());
    for (std::size_t n : t[k].siblings) EXPECT_EQ(t[n].options.initial, t[k].options.initial);
    // Neighbours: one step along u0 or w0, same objective.
    std::vector<std::size_t> expected;
    if (u > 0) expected.push_back(k - 2);
    if (u < 2) expected.push_back(k + 2);
    if (w > 0) expected.push_back(k - 1);
    if (w < 1) expected.push_back(k + 1);
    EXPECT_EQ(t[k].neighbours, expected);
  }
  EXPECT_EQ(t[18].seed_group, 1u);
  EXPECT_EQ(t[19].seed_group, 2u);  // "none": every case alone
  EXPECT_TRUE(t[19].neighbours.empty() && t[19].siblings.empty());
  const Spec siblings_only = parse_spec(Json::parse(R"({"transitions": [
      {"objective": ["forward_J1", "forward_J3"], "u0": [0, 1], "seeding": "siblings"}]})"));
  for (const auto& c : siblings_only.transitions) {
    EXPECT_EQ(c.siblings.size(), 1u);
    EXPECT_TRUE(c.neighbours.empty());
  }
}

TEST(Spec, LargeGroupsAreCutIntoSeedBlocksOf256Combinations) {
  // 300 initial states, two objectives: combinations 0-255 and 256-299 of
  // both objectives form two seed groups; neighbours across the cut are not linked.
  Json u0 = Json::array();
  for (int i = 0; i < 300; ++i) u0.push_back(0.01 * i);
  Json j = Json::parse(R"({"transitions": [{"objective": ["forward_J1", "forward_J2"]}]})");
  j["transitions"][0]["u0"] = u0;
  const Spec s = parse_spec(j);
  ASSERT_EQ(s.transitions.size(), 600u);
  EXPECT_EQ(s.transitions[255].seed_group, 0u);
  EXPECT_EQ(s.transitions[256].seed_group, 1u);
  EXPECT_EQ(s.transitions[300 + 255].seed_group, 0u);
  EXPECT_EQ(s.transitions[255].neighbours, (std::vector<std::size_t>{254}));
  EXPECT_EQ(s.transitions[256].neighbours, (std::vector<std::size_t>{257}));
  EXPECT_EQ(s.transitions[300 + 256].siblings, (std::vector<std::size_t>{256}));
  // The job list: per design one job per block, its cases in order, not contiguous.
  const JobList jobs(s);
  ASSERT_EQ(jobs.groups().size(), 2u);
  EXPECT_EQ(jobs.groups()[0].size(), 512u);
  EXPECT_EQ(jobs.groups()[0][256], 300u);
  EXPECT_EQ(jobs.place_in_group(300 + 255), 511u);
  EXPECT_EQ(jobs.place_in_group(256), 0u);
  EXPECT_TRUE(jobs.scheduled(0) && jobs.scheduled(256) && !jobs.scheduled(300));
}

TEST(Spec, RejectsBadTransitionInputNamingTheKey) {
  struct Case {
    std::string group;
    std::string must_contain;
  };
  const Case cases[] = {
      {R"({"objective": "forward_J4"})", "spec: transitions[0].objective: \"forward_J4\": unknown objective; accepted: forward_J1"},
      {R"({"objective": "forward_J1", "actuator": "slow"})", "spec: transitions[0].actuator: \"slow\": unknown actuator mode; accepted: ideal, lag, delay"},
      {R"({"objective": "forward_J1", "initial": [0, 0, 0]})", "spec: transitions[0].initial: [0,0,0]: an initial state has 6 components"},
      {R"({"objective": "forward_J1", "intervals": 0})", "spec: transitions[0].intervals: 0: must be in [1, 100000]"},
      {R"({"objective": "forward_J1", "initial": [0, 0, 0, 0, 0, 30]})", "outside the path bounds"},
      {R"({"objective": "forward_J1", "weights": {"time": -1}})", "transition.weights.time = -1: must be >= 0"},
      {R"({"objective": "forward_J1", "weights": {"tme": 1}})", "spec: transitions[0].weights.tme: unknown key (did you mean 'time'?)"},
      {R"({"objective": "forward_J1", "interval": 5})", "spec: transitions[0].interval: unknown key (did you mean 'intervals'?)"},
      {R"({"objective": "forward_flight"})", "spec: transitions[0].initial: missing"},
      {R"({"actuator": "lag"})", "spec: transitions[0].objective: missing"},
      {R"({"objective": "forward_J1", "seeding": "all"})", "spec: transitions[0].seeding: \"all\": unknown seeding; accepted: none, siblings, neighbours, siblings+neighbours"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.group);
    const std::string msg = rejection(Json::parse(R"({"transitions": [)" + c.group + "]}"));
    EXPECT_NE(msg.find(c.must_contain), std::string::npos) << msg;
  }
}

TEST(Spec, RefusesGridsAbove1e8PointsUnlessAllowed) {
  Json j = minimal();
  j["axes"]["airspeed"] = {{"start", 0}, {"stop", 26}, {"num", 20000}};
  j["axes"]["pitch"] = {{"start", -100}, {"stop", 10}, {"num", 10000}};
  EXPECT_NE(rejection(j).find("spec: axes: the grid has 200000000 points, more than 100000000; pass --allow-large"),
            std::string::npos)
      << rejection(j);
  SpecOptions o;
  o.allow_large = true;
  EXPECT_EQ(parse_spec(j, o).point_count(), 200'000'000u);
}

TEST(Spec, RefusesHugeGridsBeforeMakingTheirAxes) {
  // Two axes of 10^8 values: refused from their sizes, not after making
  // 1.6 GB of values.
  Json j = minimal();
  j["axes"]["airspeed"] = {{"start", 0}, {"stop", 26}, {"num", 100'000'000}};
  j["axes"]["pitch"] = {{"start", -100}, {"stop", 10}, {"num", 100'000'000}};
  EXPECT_NE(rejection(j).find("spec: axes: the grid has 10000000000000000 points"), std::string::npos) << rejection(j);
}

TEST(Spec, RefusesADesignProductThatWouldOverflow) {
  // 16 axes of 16 values: 2^64 designs, 0 in 64-bit arithmetic. Refused
  // from the axis sizes, before any value is made or checked.
  Json j = Json::parse(R"({"transitions": {"objective": "forward_J1"}, "axes": {}})");
  std::size_t used = 0;
  for (const auto& p : model::parameter_table())
    if (used < 16) {
      j["axes"][std::string(p.key)] = {{"start", 0}, {"stop", 1}, {"num", 16}};
      ++used;
    }
  ASSERT_EQ(used, 16u);
  EXPECT_NE(rejection(j).find("spec: axes: the design axes give 18446744073709551616 designs, more than 100000000"),
            std::string::npos)
      << rejection(j);
}

TEST(Spec, RefusesTooManyTransitionCasesBeforeMakingThem) {
  Json j = Json::parse(R"({"transitions": {"objective": "forward_J1"}})");
  Json values = Json::array();
  for (int i = 0; i < 200; ++i) values.push_back(0.01 * i);
  for (const char* c : {"u0", "w0", "x0", "z0"}) j["transitions"][c] = values;  // 1.6e9 starts
  EXPECT_NE(rejection(j).find("spec: transitions[0]: gives more than 1000000 transition cases"), std::string::npos)
      << rejection(j);
  // Within a group's limit, but not times the designs.
  Json k = Json::parse(R"({"transitions": {"objective": "forward_J1"}, "axes": {"m": {"start": 0.5, "stop": 1.5, "num": 2000}}})");
  k["transitions"]["u0"] = values;
  k["transitions"]["w0"] = values;  // 40000 cases x 2000 designs
  EXPECT_NE(rejection(k).find("spec: transitions: 80000000 transition cases (2000 design(s) x 40000), more than 1000000"),
            std::string::npos)
      << rejection(k);
}

TEST(Spec, BoundsTrimSampleCountsBeforeAnyJobAllocates) {
  Json j = minimal();
  j["trim"] = {{"curve_alpha_samples", 2147483647}};
  EXPECT_NE(rejection(j).find("trim.curve_alpha_samples = 2147483647: must be in [8, 100000]"), std::string::npos)
      << rejection(j);
}

TEST(Spec, BoundaryOnlyIsABooleanThatNeedsTheStaticAxes) {
  Json j = minimal();
  EXPECT_FALSE(parse_spec(j).boundary_only);
  EXPECT_TRUE(parse_spec(j).trim.no_trim_residual);
  j["boundary_only"] = true;
  const Spec s = parse_spec(j);
  EXPECT_TRUE(s.boundary_only);
  EXPECT_FALSE(s.trim.no_trim_residual);  // no grid stores the residuals
  EXPECT_EQ(s.point_count(), 12u);        // the search grid is still classified
  j["boundary_only"] = "yes";
  EXPECT_NE(rejection(j).find("boundary_only: \"yes\": must be true or false"), std::string::npos) << rejection(j);
  const Json transitions_only = Json::parse(R"({"transitions": {"objective": "hover_climb"}, "boundary_only": true})");
  EXPECT_NE(rejection(transitions_only).find("boundary_only: true needs the static axes: give axes.airspeed"),
            std::string::npos)
      << rejection(transitions_only);
}

TEST(Spec, StaticTimeLimitIsChecked) {
  Json j = minimal();
  EXPECT_EQ(parse_spec(j).trim.time_limit_s, 600);
  j["trim"] = {{"time_limit", 2.5}};
  EXPECT_EQ(parse_spec(j).trim.time_limit_s, 2.5);
  j["trim"] = {{"time_limit", 0}};
  EXPECT_NE(rejection(j).find("trim.time_limit = 0 s: must be in (0, 1e6]"), std::string::npos) << rejection(j);
}

TEST(Spec, LoadRefusesDuplicateKeysInTheFile) {
  const auto path = std::filesystem::temp_directory_path() / ("tailsweep_spec_dup_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(path);
    out << R"({"vehicle": {"m": -1, "m": 0.8}, "axes": {"airspeed": [0], "pitch": [0]}})";
  }
  try {
    load_spec(path);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("key vehicle.m: duplicate key 'm'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tailsweep::jobs

namespace tailsweep::jobs {
namespace {

TEST(Spec, SensitivitiesAreOffByDefaultAndTrueAsksForEveryParameter) {
  EXPECT_TRUE(parse_spec(minimal()).sensitivity_parameters.empty());
  Json j = minimal();
  j["sensitivities"] = false;
  EXPECT_TRUE(parse_spec(j).sensitivity_parameters.empty());
  j["sensitivities"] = true;
  const Spec s = parse_spec(j);
  ASSERT_EQ(s.sensitivity_parameters.size(), model::parameter_table().size());
  for (std::size_t i = 0; i < s.sensitivity_parameters.size(); ++i) EXPECT_EQ(s.sensitivity_parameters[i], i);
}

TEST(Spec, SensitivitiesListKeepsItsOrderAndRejectsUnknownOrRepeatedSymbols) {
  Json j = minimal();
  j["sensitivities"] = Json::array({"T_cap", "m"});
  const Spec s = parse_spec(j);
  ASSERT_EQ(s.sensitivity_parameters.size(), 2u);
  EXPECT_EQ(model::parameter_table()[s.sensitivity_parameters[0]].key, "T_cap");
  EXPECT_EQ(model::parameter_table()[s.sensitivity_parameters[1]].key, "m");
  j["sensitivities"] = Json::array({"m", "T_cpa"});
  EXPECT_NE(rejection(j).find("sensitivities[1]: \"T_cpa\" is not a vehicle parameter"), std::string::npos)
      << rejection(j);
  EXPECT_NE(rejection(j).find("did you mean \"T_cap\""), std::string::npos);
  j["sensitivities"] = Json::array({"m", "m"});
  EXPECT_NE(rejection(j).find("sensitivities[1]: \"m\" is listed twice"), std::string::npos) << rejection(j);
  j["sensitivities"] = Json::array();
  EXPECT_NE(rejection(j).find("sensitivities: []: must be true, false or a non-empty list"), std::string::npos)
      << rejection(j);
  j["sensitivities"] = Json::array({3});
  EXPECT_NE(rejection(j).find("sensitivities[0]: 3: must be a parameter symbol"), std::string::npos)
      << rejection(j);
}

}  // namespace
}  // namespace tailsweep::jobs
