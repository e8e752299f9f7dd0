// Tests of SweepWriter's transition cases (outputs/sweep_file.hpp): cases
// submitted out of order from several threads land in case order in
// /transitions and as CF contiguous ragged slices of /trajectories, angles
// in degrees, messages deduplicated into /messages, cases never submitted
// keep row_size 0; every axis has its dimension scale.
#include <gtest/gtest.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/h5.hpp"
#include "tailsweep/outputs/sweep_file.hpp"
#include "test_support.hpp"

namespace tailsweep::outputs {
namespace {

using engine::Objective;
using engine::TransitionStatus;
using model::ActuatorMode;

using test::kDegPerRad;
using test::TempFile;

DesignTable two_designs() {
  DesignTable designs;
  designs.count = 2;
  designs.names = {"m"};
  designs.units = {"kg"};
  designs.values = {{0.87, 1.1}};
  return designs;
}

StaticAxes small_axes() { return {{-90.0, 0.0}, {0.0, 10.0}}; }

RunInfo run_info(bool complete = true) {
  RunInfo info = test::test_run_info("transition test");
  info.complete = complete;
  return info;
}

/// Samples of case k: uneven, and case 2 spans more than one 8192-sample chunk.
std::size_t samples_of(std::size_t k) { return k == 2 ? 9000 : 5 + 7 * k; }

/// Sample i of case k at time step 0.01 s: every quantity distinct per (k, i).
double sample_value(std::size_t k, std::size_t i, double channel) {
  return static_cast<double>(k) + 1e-3 * static_cast<double>(i) + 0.1 * channel;
}

/// A distinct synthetic transition case k with `samples` trajectory samples
/// and `intervals` command intervals.
TransitionCase synthetic_case(std::size_t k, std::size_t samples, std::size_t intervals = 3) {
  TransitionCase c;
  c.design = k % 2;
  c.objective = static_cast<Objective>(k % 8);
  c.actuator = static_cast<ActuatorMode>(k % 3);
  c.initial = {0.5 * static_cast<double>(k), -0.1, 0.02, 1.0, -2.0, -0.01 * static_cast<double>(k)};
  c.target_value = 12.0 + static_cast<double>(k);
  engine::TransitionResult& r = c.result;
  r.status = static_cast<TransitionStatus>(1 + k % 5);
  r.final_time = 1.0 + static_cast<double>(k);
  r.final_error = 1e-3 * static_cast<double>(k);
  r.dh_final = -0.5 * static_cast<double>(k);
  r.dh_max_loss = 0.25 * static_cast<double>(k);
  r.alpha_in_max = 0.1;
  r.alpha_out_max = 0.2 + 0.01 * static_cast<double>(k);
  r.q_max = 0.3;
  r.feasible = k % 2 == 0;
  r.objective_value = 10.0 * static_cast<double>(k);
  r.iterations = static_cast<int>(20 + k);
  r.evaluations = static_cast<int>(40 + k);
  r.final_accel = 0.01 * static_cast<double>(k);
  r.final_pitch_accel = 0.002 * static_cast<double>(k);
  r.optimality = 1e-5 * static_cast<double>(k);
  r.starts_tried = static_cast<int>(1 + k);
  r.best_start = static_cast<engine::StartKind>(k % enum_count<engine::StartKind>);
  r.wall_s = 0.5;
  for (std::size_t i = 0; i < intervals; ++i) {
    r.commands.elevon.push_back(0.01 * static_cast<double>(i + k));
    r.commands.thrust.push_back(5.0 + static_cast<double>(i));
  }
  r.commands.final_time = r.final_time;
  engine::Trajectory& t = r.trajectory;
  for (std::size_t i = 0; i < samples; ++i) {
    t.time.push_back(0.01 * static_cast<double>(i));
    t.state.push_back({sample_value(k, i, 0), sample_value(k, i, 1), sample_value(k, i, 2),
                       sample_value(k, i, 3), sample_value(k, i, 4), sample_value(k, i, 5)});
    t.thrust_cmd.push_back(sample_value(k, i, 6));
    t.elevon_cmd.push_back(sample_value(k, i, 7));
    t.thrust.push_back(sample_value(k, i, 8));
    t.elevon.push_back(sample_value(k, i, 9));
    t.thrust_limit.push_back(sample_value(k, i, 10));
    t.alpha_in.push_back(sample_value(k, i, 11));
    t.alpha_out.push_back(sample_value(k, i, 12));
    t.airspeed.push_back(sample_value(k, i, 13));
  }
  return c;
}

template <class T>
std::vector<T> read(hid_t group, const char* name) {
  Handle dataset = open_dataset(group, name);
  return read_dataset<T>(dataset.id());
}

/// The elements [start, start + size) of a 1-D vector.
std::vector<double> slice(const std::vector<double>& values, std::int64_t start, std::int32_t size) {
  return {values.begin() + start, values.begin() + start + size};
}

/// The 1-D variable-length string dataset `name` of `group`.
std::vector<std::string> read_strings(hid_t group, const char* name) {
  Handle dataset = open_dataset(group, name);
  const std::size_t n = dataset_dims(dataset.id()).at(0);
  std::vector<char*> pointers(n, nullptr);
  Handle type = make_handle("H5Tcopy", H5Tcopy, H5T_C_S1);
  H5Tset_size(type.id(), H5T_VARIABLE);
  H5Tset_cset(type.id(), H5T_CSET_UTF8);
  if (n > 0) {
    call_checked("H5Dread", H5Dread, dataset.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                 pointers.data());
  }
  std::vector<std::string> texts(pointers.begin(), pointers.end());
  for (char* pointer : pointers) H5free_memory(pointer);
  return texts;
}

/// Name of the dimension scale attached to axis `axis` of `dataset`.
std::string scale_name(hid_t dataset, unsigned axis) {
  std::string name;
  H5DSiterate_scales(dataset, axis, nullptr,
                     [](hid_t, unsigned, hid_t scale, void* out) -> herr_t {
                       char buffer[64] = "";
                       H5DSget_scale_name(scale, buffer, sizeof buffer);
                       *static_cast<std::string*>(out) = buffer;
                       return 1;
                     },
                     &name);
  return name;
}

/// Writes `n` cases, case k of samples_of(k) samples, submitted by two
/// threads in descending order (one the odd cases, one the even), skipping
/// `skipped`; then finishes the file.
void write_cases(const std::string& path, std::size_t n, const std::vector<std::size_t>& skipped = {},
                 bool complete = true) {
  SweepWriter writer(path, two_designs(), small_axes(), TransitionAxes{n}, 2);
  std::vector<std::thread> workers;
  for (std::size_t parity = 0; parity < 2; ++parity) {
    workers.emplace_back([&, parity] {
      for (std::size_t k = n; k-- > 0;) {
        if (k % 2 != parity || std::ranges::find(skipped, k) != skipped.end()) continue;
        writer.submit_transition(k, synthetic_case(k, samples_of(k)));
      }
    });
  }
  for (std::thread& worker : workers) worker.join();
  writer.finish(run_info(complete));
}

TEST(TransitionFile, CasesSubmittedOutOfOrderFromTwoThreadsComeBackInCaseOrder) {
  TempFile file;
  constexpr std::size_t kCases = 6;
  write_cases(file.path(), kCases);
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "the writer left objects open";

  Handle h5 = open_file(file.path());
  Handle transitions = open_group(h5.id(), "transitions");
  EXPECT_EQ(read<int>(transitions.id(), "case"), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  const auto design = read<int>(transitions.id(), "design");
  const auto objective = read<int>(transitions.id(), "objective");
  const auto actuator = read<int>(transitions.id(), "actuator_mode");
  const auto status = read<int>(transitions.id(), "status");
  const auto feasible = read<int>(transitions.id(), "feasible");
  const auto iterations = read<int>(transitions.id(), "iterations");
  const auto evaluations = read<int>(transitions.id(), "evaluations");
  const auto u0 = read<double>(transitions.id(), "u0");
  const auto target_speed = read<double>(transitions.id(), "target_speed");
  const auto target_gain = read<double>(transitions.id(), "target_altitude_gain");
  const auto t_final = read<double>(transitions.id(), "t_final");
  const auto dh_final = read<double>(transitions.id(), "dh_final");
  const auto objective_value = read<double>(transitions.id(), "objective_value");
  const auto final_accel = read<double>(transitions.id(), "final_accel");
  const auto final_pitch_accel = read<double>(transitions.id(), "final_pitch_accel");
  const auto starts_tried = read<int>(transitions.id(), "starts_tried");
  const auto best_start = read<int>(transitions.id(), "best_start");
  const auto thrust_cmd_k = read<double>(transitions.id(), "thrust_cmd_k");
  for (std::size_t k = 0; k < kCases; ++k) {
    SCOPED_TRACE(testing::Message() << "case " << k);
    const TransitionCase c = synthetic_case(k, 0);
    EXPECT_EQ(design[k], static_cast<int>(c.design));
    EXPECT_EQ(objective[k], static_cast<int>(c.objective));
    EXPECT_EQ(actuator[k], static_cast<int>(c.actuator));
    EXPECT_EQ(status[k], static_cast<int>(c.result.status));
    EXPECT_EQ(feasible[k], c.result.feasible ? 1 : 0);
    EXPECT_EQ(iterations[k], c.result.iterations);
    EXPECT_EQ(evaluations[k], c.result.evaluations);
    EXPECT_DOUBLE_EQ(u0[k], c.initial[model::kU]);
    // The target under its own unit: a speed, or forward_J3's altitude gain.
    const bool gain = c.objective == engine::Objective::kForwardJ3;
    EXPECT_TRUE(std::isnan(gain ? target_speed[k] : target_gain[k]));
    EXPECT_DOUBLE_EQ(gain ? target_gain[k] : target_speed[k], c.target_value);
    EXPECT_DOUBLE_EQ(t_final[k], c.result.final_time);
    EXPECT_DOUBLE_EQ(dh_final[k], c.result.dh_final);
    EXPECT_DOUBLE_EQ(objective_value[k], c.result.objective_value);
    EXPECT_DOUBLE_EQ(final_accel[k], c.result.final_accel);
    EXPECT_DOUBLE_EQ(final_pitch_accel[k], model::rad_to_deg(c.result.final_pitch_accel));
    EXPECT_EQ(starts_tried[k], c.result.starts_tried);
    EXPECT_EQ(best_start[k], static_cast<int>(c.result.best_start));
    for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(thrust_cmd_k[k * 3 + i], c.result.commands.thrust[i]);
  }

  // featureType at file level, where CF tools look; the case variable is
  // the trajectory's identifier.
  EXPECT_EQ(read_string_attribute(h5.id(), "featureType"), "trajectory");
  Handle trajectories = open_group(h5.id(), "trajectories");
  EXPECT_FALSE(has_attribute(trajectories.id(), "featureType"));
  EXPECT_EQ(read_string_attribute(open_dataset(trajectories.id(), "case").id(), "cf_role"), "trajectory_id");
  const auto row_size = read<std::int32_t>(trajectories.id(), "row_size");
  const auto row_start = read<std::int64_t>(trajectories.id(), "row_start");
  const auto time = read<double>(trajectories.id(), "time");
  const auto u = read<double>(trajectories.id(), "u");
  const auto h = read<double>(trajectories.id(), "h");
  const auto z = read<double>(trajectories.id(), "z");
  const auto thrust_limit = read<double>(trajectories.id(), "thrust_limit");
  const auto obs = read<std::int64_t>(trajectories.id(), "obs");
  ASSERT_EQ(row_size.size(), kCases);
  std::int64_t start = 0;
  for (std::size_t k = 0; k < kCases; ++k) {
    SCOPED_TRACE(testing::Message() << "case " << k);
    EXPECT_EQ(row_size[k], static_cast<std::int32_t>(samples_of(k)));
    EXPECT_EQ(row_start[k], start);
    const TransitionCase c = synthetic_case(k, samples_of(k));
    const engine::Trajectory& t = c.result.trajectory;
    EXPECT_EQ(slice(time, start, row_size[k]), t.time);
    EXPECT_EQ(slice(thrust_limit, start, row_size[k]), t.thrust_limit);
    for (std::size_t i = 0; i < samples_of(k); ++i) {
      EXPECT_EQ(u[static_cast<std::size_t>(start) + i], t.state[i][model::kU]);
      EXPECT_EQ(h[static_cast<std::size_t>(start) + i], -t.state[i][model::kZ]);
      EXPECT_EQ(z[static_cast<std::size_t>(start) + i], t.state[i][model::kZ]);
    }
    start += row_size[k];
  }
  ASSERT_EQ(time.size(), static_cast<std::size_t>(start));
  std::vector<std::int64_t> expected_obs(time.size());
  std::iota(expected_obs.begin(), expected_obs.end(), 0);
  EXPECT_EQ(obs, expected_obs);
}

TEST(TransitionFile, WritesAnglesAndAngularRatesInDegrees) {
  TempFile file;
  write_cases(file.path(), 2);
  Handle h5 = open_file(file.path());
  Handle transitions = open_group(h5.id(), "transitions");
  const TransitionCase c = synthetic_case(1, samples_of(1));
  const auto theta0 = read<double>(transitions.id(), "theta0");
  const auto q0 = read<double>(transitions.id(), "q0");
  const auto alpha_in_max = read<double>(transitions.id(), "alpha_in_max");
  const auto alpha_out_max = read<double>(transitions.id(), "alpha_out_max");
  const auto q_max = read<double>(transitions.id(), "q_max");
  const auto elevon_cmd_k = read<double>(transitions.id(), "elevon_cmd_k");
  EXPECT_DOUBLE_EQ(theta0[1], c.initial[model::kTheta] * kDegPerRad);
  EXPECT_DOUBLE_EQ(q0[1], c.initial[model::kQ] * kDegPerRad);
  EXPECT_DOUBLE_EQ(alpha_in_max[1], c.result.alpha_in_max * kDegPerRad);
  EXPECT_DOUBLE_EQ(alpha_out_max[1], c.result.alpha_out_max * kDegPerRad);
  EXPECT_DOUBLE_EQ(q_max[1], c.result.q_max * kDegPerRad);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(elevon_cmd_k[3 + i], c.result.commands.elevon[i] * kDegPerRad);
  }

  Handle trajectories = open_group(h5.id(), "trajectories");
  const auto start = static_cast<std::size_t>(read<std::int64_t>(trajectories.id(), "row_start")[1]);
  const engine::Trajectory& t = c.result.trajectory;
  const struct {
    const char* name;
    double (*expected)(const engine::Trajectory&, std::size_t);
  } angles[] = {
      {"theta", [](const engine::Trajectory& t, std::size_t i) { return t.state[i][model::kTheta]; }},
      {"q", [](const engine::Trajectory& t, std::size_t i) { return t.state[i][model::kQ]; }},
      {"alpha_in", [](const engine::Trajectory& t, std::size_t i) { return t.alpha_in[i]; }},
      {"alpha_out", [](const engine::Trajectory& t, std::size_t i) { return t.alpha_out[i]; }},
      {"elevon", [](const engine::Trajectory& t, std::size_t i) { return t.elevon[i]; }},
      {"elevon_cmd", [](const engine::Trajectory& t, std::size_t i) { return t.elevon_cmd[i]; }},
  };
  for (const auto& angle : angles) {
    SCOPED_TRACE(angle.name);
    const auto values = read<double>(trajectories.id(), angle.name);
    for (std::size_t i = 0; i < t.time.size(); ++i) {
      EXPECT_DOUBLE_EQ(values[start + i], angle.expected(t, i) * kDegPerRad);
    }
  }
  // Speeds and thrusts stay SI.
  const auto airspeed = read<double>(trajectories.id(), "V");
  const auto thrust = read<double>(trajectories.id(), "thrust");
  EXPECT_DOUBLE_EQ(airspeed[start], t.airspeed[0]);
  EXPECT_DOUBLE_EQ(thrust[start], t.thrust[0]);
}

TEST(TransitionFile, DeduplicatesMessagesInOrderOfFirstAppearanceByCase) {
  TempFile file;
  const std::vector<std::string> messages{"", "iteration limit", "NaN in the trajectory",
                                          "iteration limit", "", "time limit"};
  {
    SweepWriter writer(file.path(), two_designs(), small_axes(), TransitionAxes{messages.size() + 1});
    // Submitted last first: ids follow the case order, not the arrival order.
    for (std::size_t k = messages.size(); k-- > 0;) {
      TransitionCase c = synthetic_case(k, 4);
      c.result.message = messages[k];
      writer.submit_transition(k, c);
    }
    writer.finish(run_info());  // the last case never arrives: no message
  }
  Handle h5 = open_file(file.path());
  Handle group = open_group(h5.id(), "messages");
  EXPECT_EQ(read_strings(group.id(), "text"),
            (std::vector<std::string>{"iteration limit", "NaN in the trajectory", "time limit"}));
  EXPECT_EQ(read<int>(group.id(), "message"), (std::vector<int>{0, 1, 2}));
  Handle transitions = open_group(h5.id(), "transitions");
  EXPECT_EQ(read<int>(transitions.id(), "message_id"), (std::vector<int>{-1, 0, 1, 0, -1, 2, -1}));
}

TEST(TransitionFile, WritesAnEmptyMessageDimensionWhenNoCaseHasAMessage) {
  TempFile file;
  write_cases(file.path(), 2);
  Handle h5 = open_file(file.path());
  Handle group = open_group(h5.id(), "messages");
  Handle message = open_dataset(group.id(), "message");
  EXPECT_TRUE(is_dimension_scale(message.id()));
  EXPECT_EQ(dataset_dims(message.id()), (std::vector<hsize_t>{0}));
  EXPECT_TRUE(read_strings(group.id(), "text").empty());
}

TEST(TransitionFile, CasesNeverSubmittedKeepRowSizeZeroAndFillValues) {
  TempFile file;
  constexpr std::size_t kCases = 5;
  write_cases(file.path(), kCases, {1, 4}, false);
  Handle h5 = open_file(file.path());
  EXPECT_EQ(read_string_attribute(h5.id(), "run_status"), "partial");
  Handle trajectories = open_group(h5.id(), "trajectories");
  const auto row_size = read<std::int32_t>(trajectories.id(), "row_size");
  const auto row_start = read<std::int64_t>(trajectories.id(), "row_start");
  const auto time = read<double>(trajectories.id(), "time");
  EXPECT_EQ(row_size, (std::vector<std::int32_t>{5, 0, 9000, 26, 0}));
  EXPECT_EQ(row_start, (std::vector<std::int64_t>{0, 5, 5, 9005, 9031}));
  ASSERT_EQ(time.size(), 9031u);
  for (std::size_t k : {0u, 2u, 3u}) {
    EXPECT_EQ(slice(time, row_start[k], row_size[k]), synthetic_case(k, samples_of(k)).result.trajectory.time)
        << "case " << k;
  }
  Handle transitions = open_group(h5.id(), "transitions");
  const auto status = read<int>(transitions.id(), "status");
  const auto t_final = read<double>(transitions.id(), "t_final");
  const auto elevon_cmd_k = read<double>(transitions.id(), "elevon_cmd_k");
  for (std::size_t k : {1u, 4u}) {
    EXPECT_EQ(status[k], 0) << "not_run";
    EXPECT_TRUE(std::isnan(t_final[k]));
    EXPECT_TRUE(std::isnan(elevon_cmd_k[k * 3]));
  }
  EXPECT_EQ(status[2], static_cast<int>(synthetic_case(2, 0).result.status));
}

TEST(TransitionFile, AnUnfinishedWriterStillWritesTheCasesThatArrived) {
  TempFile file;
  {
    SweepWriter writer(file.path(), two_designs(), small_axes(), TransitionAxes{3});
    writer.submit_transition(2, synthetic_case(2, 10));
    writer.submit_transition(0, synthetic_case(0, 4));
  }  // destroyed without finish()
  Handle h5 = open_file(file.path());
  EXPECT_EQ(read_string_attribute(h5.id(), "run_status"), "partial");
  Handle trajectories = open_group(h5.id(), "trajectories");
  EXPECT_EQ(read<std::int32_t>(trajectories.id(), "row_size"), (std::vector<std::int32_t>{4, 0, 10}));
  EXPECT_EQ(read<double>(trajectories.id(), "time").size(), 14u);
}

TEST(TransitionFile, PadsCommandsWithNanToTheLongestCase) {
  TempFile file;
  {
    SweepWriter writer(file.path(), two_designs(), small_axes(), TransitionAxes{2});
    writer.submit_transition(0, synthetic_case(0, 3, 2));
    writer.submit_transition(1, synthetic_case(1, 3, 4));
    writer.finish(run_info());
  }
  Handle h5 = open_file(file.path());
  Handle transitions = open_group(h5.id(), "transitions");
  EXPECT_EQ(read<int>(transitions.id(), "interval"), (std::vector<int>{0, 1, 2, 3}));
  const auto thrust = read<double>(transitions.id(), "thrust_cmd_k");
  ASSERT_EQ(thrust.size(), 8u);
  EXPECT_EQ(thrust[1], 6.0);
  EXPECT_TRUE(std::isnan(thrust[2]));
  EXPECT_TRUE(std::isnan(thrust[3]));
  EXPECT_EQ(thrust[7], 8.0);
}

TEST(TransitionFile, AttachesTheDimensionScalesOfItsOwnGroupToEveryAxis) {
  TempFile file;
  write_cases(file.path(), 3);
  Handle h5 = open_file(file.path());
  struct Group {
    const char* name;
    std::vector<std::string> coordinates;
  };
  for (const Group& g : {Group{"transitions", {"case", "interval"}},
                         Group{"trajectories", {"case", "obs"}}, Group{"messages", {"message"}}}) {
    Handle group = open_group(h5.id(), g.name);
    H5G_info_t info;
    H5Gget_info(group.id(), &info);
    ASSERT_GT(info.nlinks, 0u) << g.name;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      char name[64];
      H5Lget_name_by_idx(group.id(), ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name, sizeof name,
                         H5P_DEFAULT);
      SCOPED_TRACE(std::string(g.name) + "/" + name);
      Handle dataset = open_dataset(group.id(), name);
      const bool coordinate = std::ranges::find(g.coordinates, name) != g.coordinates.end();
      EXPECT_EQ(is_dimension_scale(dataset.id()), coordinate);
      EXPECT_TRUE(has_attribute(dataset.id(), "long_name"));
      if (std::string(name) != "text" && std::string(name) != "job_id") {  // texts have no units
        EXPECT_TRUE(has_attribute(dataset.id(), "units"));
      }
      if (coordinate) {
        EXPECT_FALSE(has_attribute(dataset.id(), "_FillValue"));
        continue;
      }
      const std::size_t rank = dataset_dims(dataset.id()).size();
      for (unsigned axis = 0; axis < rank; ++axis) {
        const std::string scale = scale_name(dataset.id(), axis);
        EXPECT_NE(std::ranges::find(g.coordinates, scale), g.coordinates.end()) << "axis " << axis;
        Handle scale_dataset = open_dataset(group.id(), scale.c_str());
        EXPECT_TRUE(is_scale_attached(dataset.id(), scale_dataset.id(), axis));
      }
    }
  }
  Handle transitions = open_group(h5.id(), "transitions");
  const auto flags = [&](const char* name) {
    Handle dataset = open_dataset(transitions.id(), name);
    return read_string_attribute(dataset.id(), "flag_meanings");
  };
  EXPECT_EQ(flags("objective"),
            "forward_J1 forward_J2 forward_J3 backward_J1 backward_J2 backward_J3 hover_climb "
            "forward_flight");
  EXPECT_EQ(flags("actuator_mode"), "ideal lag delay");
  EXPECT_EQ(flags("status"), "not_run converged not_converged infeasible time_limit error");
  EXPECT_EQ(flags("feasible"), "infeasible feasible");
  Handle status = open_dataset(transitions.id(), "status");
  EXPECT_EQ(read_attribute<int>(status.id(), "flag_values"), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_FALSE(has_attribute(status.id(), "_FillValue"));  // 0 is the flag not_run
  Handle t_final = open_dataset(transitions.id(), "t_final");
  EXPECT_TRUE(std::isnan(read_attribute<double>(t_final.id(), "_FillValue").at(0)));
  for (const char* name : {"design", "objective", "feasible", "iterations", "message_id"}) {
    Handle dataset = open_dataset(transitions.id(), name);
    EXPECT_FALSE(has_attribute(dataset.id(), "_FillValue")) << name;
  }
}

TEST(TransitionFile, WritesNoTransitionGroupsWithoutCases) {
  TempFile file;
  SweepWriter(file.path(), two_designs(), small_axes()).finish(run_info());
  Handle h5 = open_file(file.path());
  for (const char* name : {"transitions", "trajectories", "messages"}) {
    EXPECT_EQ(H5Lexists(h5.id(), name, H5P_DEFAULT), 0) << name;
  }
}

TEST(TransitionFile, RejectsABadCaseIndexARepeatedCaseAndRaggedTrajectoryArrays) {
  TempFile file;
  SweepWriter writer(file.path(), two_designs(), small_axes(), TransitionAxes{2});
  EXPECT_THROW(writer.submit_transition(2, synthetic_case(0, 3)), std::invalid_argument);
  TransitionCase bad_design = synthetic_case(0, 3);
  bad_design.design = 2;
  EXPECT_THROW(writer.submit_transition(0, bad_design), std::invalid_argument);
  TransitionCase ragged = synthetic_case(0, 3);
  ragged.result.trajectory.alpha_in.pop_back();
  EXPECT_THROW(writer.submit_transition(0, ragged), std::invalid_argument);
  writer.submit_transition(0, synthetic_case(0, 3));
  EXPECT_THROW(writer.submit_transition(0, synthetic_case(0, 3)), std::invalid_argument);
  writer.finish(run_info());
  EXPECT_THROW(writer.submit_transition(1, synthetic_case(1, 3)), std::logic_error);
}

}  // namespace
}  // namespace tailsweep::outputs
