// The sweep runner: identical datasets on any thread count, failures kept
// per point, outputs never overwritten by accident.
#include "tailsweep/jobs/runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>

#include "../../jobs/src/reuse.hpp"
#include "tailsweep/engine/transition.hpp"
#include "tailsweep/jobs/journal.hpp"
#include "tailsweep/outputs/file_info.hpp"
#include "tailsweep/outputs/h5.hpp"

namespace tailsweep::jobs {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// `name` in a folder of this source tree's tests, with its .part,
/// .journal and .lock removed.
fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("tailsweep_runner_test_" + std::to_string(std::hash<std::string>{}(TAILSWEEP_SOURCE_DIR)));
  fs::create_directories(dir);
  for (const char* suffix : {"", ".part", ".journal", ".lock"}) fs::remove(dir / (name + suffix));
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
        "/static/boundary_airspeed", "/static/roots", "/static/interval_lo", "/static/interval_hi",
        "/static/boundary_ring_size", "/static/boundary_ring_design", "/designs/m"}) {
    SCOPED_TRACE(name);
    const auto x = read(one, name);
    EXPECT_FALSE(x.empty());
    EXPECT_TRUE(bitwise_equal(x, read(two, name)));
  }
  EXPECT_FALSE(fs::exists(one.string() + ".part"));
}

/// Two designs, forward J1 and J2 (siblings) and the hover climb, two
/// actuator modes, two neighbouring initial states: per design one seed
/// group of 12 cases; `seeding` as given; `top`: more top-level keys,
/// each followed by a comma.
Spec seeded_spec(const std::string& seeding = "siblings+neighbours", const std::string& top = "") {
  return parse_spec(Json::parse(R"({"axes": {"m": [0.8, 0.9]}, )" + top + R"("transitions": [
      {"objective": ["forward_J1", "forward_J2", "hover_climb"], "actuator": ["lag", "delay"], "u0": [0, 1],
       "intervals": 6, "starts": 3, "seeding": ")" + seeding + R"("}]})"));
}

TEST(Runner, TransitionJobsGiveIdenticalDatasetsOnAnyThreadCount) {
  const Spec s = seeded_spec("siblings+neighbours", R"("sensitivities": ["m", "CD0"], )");
  const fs::path one = temp_file("tr_one.h5"), two = temp_file("tr_two.h5");
  const RunSummary a = run(s, one, 1);
  const RunSummary b = run(s, two, 2);
  EXPECT_EQ(a.case_counts, b.case_counts);
  EXPECT_EQ(a.jobs, 24u);
  for (const char* name : {"/transitions/t_final", "/transitions/status", "/transitions/design",
                           "/transitions/iterations", "/transitions/final_error", "/transitions/objective_value",
                           "/transitions/best_start", "/transitions/starts_tried", "/trajectories/row_size",
                           "/trajectories/u", "/trajectories/theta", "/trajectories/thrust",
                           "/sensitivities/d_objective", "/sensitivities/d_t_final", "/sensitivities/d_dh_final",
                           "/sensitivities/d_dh_max_loss", "/sensitivities/sensitivity_valid"}) {
    SCOPED_TRACE(name);
    const auto x = read(one, name);
    EXPECT_FALSE(x.empty());
    EXPECT_TRUE(bitwise_equal(x, read(two, name)));
  }
  // Cases are design-major: the second design's cases follow the first's.
  std::vector<double> designs(24, 0.0);
  std::fill(designs.begin() + 12, designs.end(), 1.0);
  EXPECT_EQ(read(one, "/transitions/design"), designs);
}

TEST(Runner, ASeededCaseIsNeverWorseThanItsOwnStarts) {
  const fs::path seeded = temp_file("seeded.h5"), alone = temp_file("unseeded.h5");
  run(seeded_spec(), seeded, 2);
  run(seeded_spec("none"), alone, 2);
  const auto status = read(seeded, "/transitions/status"), status0 = read(alone, "/transitions/status");
  const auto J = read(seeded, "/transitions/objective_value"), J0 = read(alone, "/transitions/objective_value");
  const auto tried = read(seeded, "/transitions/starts_tried"), tried0 = read(alone, "/transitions/starts_tried");
  const auto best = read(seeded, "/transitions/best_start");
  ASSERT_EQ(status.size(), 24u);
  std::size_t seeds_tried = 0;
  for (std::size_t c = 0; c < status.size(); ++c) {
    SCOPED_TRACE(c);
    // Status codes rank the results (converged 1 before not_converged 2 ...).
    EXPECT_LE(status[c], status0[c]);
    if (status[c] == status0[c]) {
      EXPECT_LE(J[c], J0[c]);
    }
    // A case's own starts are the unseeded run's, bit for bit: where no
    // seed won, the answer is the same.
    const bool seed_won = best[c] == static_cast<double>(engine::StartKind::kSibling) ||
                          best[c] == static_cast<double>(engine::StartKind::kNeighbour);
    if (!seed_won) {
      EXPECT_EQ(J[c], J0[c]);
    }
    EXPECT_GE(tried[c], tried0[c]);
    seeds_tried += static_cast<std::size_t>(tried[c] - tried0[c]);
  }
  EXPECT_GT(seeds_tried, 0u);
}

TEST(Runner, AResumeRunsASeedGroupJournalledInPartAgainWhole) {
  const fs::path ref = temp_file("group_ref.h5"), out = temp_file("group_part.h5");
  run(seeded_spec(), ref, 2);
  // The journal of a run stopped after the first record of a group.
  const internal::FileJobs done = internal::read_file_jobs(ref.string());
  {
    Journal journal(journal_path(out.string()), done.contents.spec_source, done.contents.spec_resolved);
    const auto& [job, c] = *done.contents.transitions.begin();
    journal.append_transition(job, done.contents.ids.at(job), c);
  }
  std::ostringstream notices;
  RunOptions o;
  o.threads = 2;
  o.progress = false;
  o.notice_stream = &notices;
  const RunSummary r = resume_sweep(out.string(), o);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.jobs_reloaded, 0u);
  EXPECT_NE(notices.str().find("1 journal record(s) of seed groups the run left unfinished"), std::string::npos)
      << notices.str();
  for (const char* name : {"/transitions/t_final", "/transitions/status", "/transitions/objective_value",
                           "/transitions/best_start", "/transitions/starts_tried", "/trajectories/u",
                           "/trajectories/theta"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(bitwise_equal(read(ref, name), read(out, name)));
  }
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
  const std::size_t failed_jobs = outputs::dataset_dims(messages.id()).at(0);
  EXPECT_GE(failed_jobs, 2u);  // the failing design's columns (at V = 0 nothing overflows)
  // info reads the 1-D texts as an array (once a scalar read that overran
  // its one-pointer buffer with two or more).
  const outputs::FileInfo info = outputs::read_file_info(out.string());
  EXPECT_EQ(info.provenance.at("failed static jobs").rfind(std::to_string(failed_jobs) + " (first: design 1, ", 0), 0u)
      << info.provenance.at("failed static jobs");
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

std::string failure(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Runner, ASecondWriterOfTheSameOutputStopsAtOnceNamingTheFirst) {
  const fs::path out = temp_file("locked.h5");
  // Another process's lock: flock on OUT.lock holding its pid.
  const int fd = ::open((out.string() + ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  ASSERT_EQ(::write(fd, "4242\n", 5), 5);
  const std::string run_error = failure([&] { run(small_spec(), out, 1); });
  EXPECT_NE(run_error.find("is being written by another tailsweep process (pid 4242)"), std::string::npos)
      << run_error;
  const std::string resume_error = failure([&] { resume_sweep(out.string(), RunOptions{.progress = false}); });
  EXPECT_NE(resume_error.find("(pid 4242)"), std::string::npos) << resume_error;
  // Nothing was touched: no journal, no HDF5 file.
  EXPECT_FALSE(fs::exists(out.string() + ".journal"));
  EXPECT_FALSE(fs::exists(out.string() + ".part"));
  ::close(fd);  // released: the next run takes the lock and removes it at the end
  EXPECT_TRUE(run(small_spec(), out, 1).complete);
  EXPECT_FALSE(fs::exists(out.string() + ".lock"));
}

TEST(Runner, ARunOntoAnInterruptedRunsJournalPointsToResume) {
  const fs::path out = temp_file("interrupted.h5");
  const std::atomic<bool> stop{true};
  RunOptions stopped{.progress = false, .stop = &stop};
  run_sweep(small_spec(), out.string(), stopped);
  ASSERT_TRUE(fs::exists(out.string() + ".journal"));
  const auto journal_bytes = fs::file_size(out.string() + ".journal");
  const std::string e = failure([&] { run(small_spec(), out, 1); });
  EXPECT_NE(e.find("of an interrupted run; continue it with: tailsweep resume " + out.string()), std::string::npos) << e;
  EXPECT_NE(e.find("--overwrite"), std::string::npos) << e;
  EXPECT_EQ(fs::file_size(out.string() + ".journal"), journal_bytes);  // kept as it was
  std::ostringstream notices;
  RunOptions overwrite{.overwrite = true, .progress = false, .notice_stream = &notices};
  EXPECT_TRUE(run_sweep(small_spec(), out.string(), overwrite).complete);
  EXPECT_NE(notices.str().find("--overwrite: discarding '" + out.string() + ".journal' ("), std::string::npos)
      << notices.str();
}

TEST(Runner, RefusesOutputPathsThatCannotBeAFile) {
  const fs::path dir = temp_file("a_folder");
  fs::create_directories(dir);
  EXPECT_NE(failure([&] { run(small_spec(), dir, 1); }).find("is a folder: give a file name"), std::string::npos);
  EXPECT_NE(failure([&] { run(small_spec(), dir.string() + "/", 1); }).find("ends in '/'"), std::string::npos);
  const fs::path missing = dir / "missing" / "x.h5";
  EXPECT_NE(failure([&] { run(small_spec(), missing, 1); }).find("the folder '" + missing.parent_path().string() +
                                                                  "' does not exist; create it first"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(missing.parent_path()));
  // The default output's folder is made on demand.
  RunOptions create{.progress = false, .create_directory = true};
  EXPECT_TRUE(run_sweep(small_spec(R"({})"), missing.string(), create).complete);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tailsweep::jobs
