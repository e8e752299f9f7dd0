// The sweep runner: identical datasets on any thread count, failures kept
// per point, outputs never overwritten by accident.
#include "tailsweep/jobs/runner.hpp"

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "tailsweep/outputs/h5.hpp"

namespace tailsweep::jobs {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tailsweep_runner_test_" + std::to_string(::getpid()));  // per process: test runs of other builds share the directory
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
}

Spec small_spec(const std::string& design_axis = R"({"m": [0.8, 0.95]})") {
  Json j = Json::parse(R"({"title": "runner test", "seed": 3,
    "axes": {"airspeed": {"start": 0, "stop": 26, "num": 24}, "pitch": {"start": -100, "stop": 10, "num": 31}}})");
  j["axes"].merge_patch(Json::parse(design_axis));
  return parse_spec(j);
}

RunSummary run(const Spec& s, const fs::path& out, int threads) {
  RunOptions o;
  o.threads = threads;
  o.progress = false;
  return run_sweep(s, out.string(), o);
}

std::vector<double> read(const fs::path& file, const std::string& name) {
  const outputs::Handle f = outputs::open_file(file.string());
  const outputs::Handle d = outputs::open_dataset(f.id(), name);
  return outputs::read_dataset<double>(d.id());
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Runner, OneAndTwoThreadsWriteIdenticalDatasets) {
  const Spec s = small_spec();
  const fs::path one = temp_file("one.h5"), two = temp_file("two.h5");
  const RunSummary a = run(s, one, 1);
  const RunSummary b = run(s, two, 2);
  EXPECT_EQ(a.point_counts, b.point_counts);
  EXPECT_GT(a.point_counts.at("trimmed"), 0);
  for (const char* name :
       {"/static/trimmed", "/static/status", "/static/alpha_out", "/static/alpha_in", "/static/elevon",
        "/static/thrust", "/static/flight_path", "/static/residual", "/static/iterations", "/static/v_min",
        "/static/v_max", "/static/intervals", "/static/boundary_row_size", "/static/boundary_pitch",
        "/static/boundary_airspeed", "/designs/m"}) {
    SCOPED_TRACE(name);
    const auto x = read(one, name);
    EXPECT_FALSE(x.empty());
    EXPECT_TRUE(bitwise_equal(x, read(two, name)));
  }
  EXPECT_FALSE(fs::exists(one.string() + ".part"));
}

TEST(Runner, TransitionJobsGiveIdenticalDatasetsOnAnyThreadCount) {
  const Spec s = parse_spec(Json::parse(R"({"axes": {"m": [0.8, 0.9]}, "transitions": [
      {"objective": ["forward_J1", "hover_climb"], "actuator": ["lag", "delay"], "intervals": 6}]})"));
  const fs::path one = temp_file("tr_one.h5"), two = temp_file("tr_two.h5");
  const RunSummary a = run(s, one, 1);
  const RunSummary b = run(s, two, 2);
  EXPECT_EQ(a.case_counts, b.case_counts);
  EXPECT_EQ(a.jobs, 8u);
  for (const char* name : {"/transitions/t_final", "/transitions/status", "/transitions/design",
                           "/transitions/iterations", "/transitions/final_error", "/trajectories/row_size",
                           "/trajectories/u", "/trajectories/theta", "/trajectories/thrust"}) {
    SCOPED_TRACE(name);
    const auto x = read(one, name);
    EXPECT_FALSE(x.empty());
    EXPECT_TRUE(bitwise_equal(x, read(two, name)));
  }
  // Cases are design-major: the second design's cases follow the first's.
  EXPECT_EQ(read(one, "/transitions/design"), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
}

TEST(Runner, FileIsCompleteWithProvenance) {
  const fs::path out = temp_file("prov.h5");
  run(small_spec(), out, 2);
  const outputs::Handle f = outputs::open_file(out.string());
  EXPECT_EQ(outputs::read_string_attribute(f.id(), "run_status"), "complete");
  EXPECT_EQ(outputs::read_string_attribute(f.id(), "Conventions"), "CF-1.8");
  const outputs::Handle spec = outputs::open_dataset(f.id(), "/provenance/spec_json");
  EXPECT_NE(outputs::read_string_dataset(spec.id()).find("runner test"), std::string::npos);
  const outputs::Handle veh = outputs::open_dataset(f.id(), "/provenance/vehicle_json");
  EXPECT_NE(outputs::read_string_dataset(veh.id()).find("\"T_cap\""), std::string::npos);
}

TEST(Runner, AFailingDesignDoesNotStopTheSweep) {
  // rho = 1e300 overflows the dynamic pressure: every point of that design
  // fails numerically, the other design still trims.
  const Spec s = small_spec(R"({"rho": [1.225, 1e300]})");
  const fs::path out = temp_file("fail.h5");
  const RunSummary r = run(s, out, 2);
  EXPECT_GT(r.point_counts.at("trimmed"), 0);
  EXPECT_GT(r.point_counts.at("error"), 0);
  const auto status = read(out, "/static/status");
  const std::size_t per_design = status.size() / 2;
  for (std::size_t i = per_design; i < status.size(); ++i) EXPECT_NE(status[i], 1.0);
  // Each failed job left its reason in the provenance.
  const outputs::Handle f = outputs::open_file(out.string());
  const outputs::Handle messages = outputs::open_dataset(f.id(), "/provenance/failure_message");
  EXPECT_GT(outputs::dataset_dims(messages.id()).at(0), 0u);
}

TEST(Runner, AStopRequestSavesAPartialFileMarkedAsSuch) {
  const fs::path out = temp_file("stopped.h5");
  fs::remove(out.string() + ".part");
  const std::atomic<bool> stop{true};
  RunOptions o;
  o.progress = false;
  o.stop = &stop;
  const RunSummary r = run_sweep(small_spec(), out.string(), o);
  EXPECT_FALSE(r.complete);
  EXPECT_LT(r.jobs_done, r.jobs);
  EXPECT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(out.string() + ".part"));
  const outputs::Handle f = outputs::open_file(out.string() + ".part");
  EXPECT_EQ(outputs::read_string_attribute(f.id(), "run_status"), "partial");
}

TEST(Runner, RefusesToOverwriteWithoutPermission) {
  const fs::path out = temp_file("exists.h5");
  run(small_spec(R"({})"), out, 1);
  EXPECT_THROW(run(small_spec(R"({})"), out, 1), std::invalid_argument);
  RunOptions o;
  o.overwrite = true;
  o.progress = false;
  EXPECT_NO_THROW(run_sweep(small_spec(R"({})"), out.string(), o));
}

}  // namespace
}  // namespace tailsweep::jobs
