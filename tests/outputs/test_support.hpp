// Scaffolding shared by the output-layer tests and write_synthetic_file: a
// temporary file path per test, the rad-to-degree factor the checks use and
// a complete RunInfo of fixed, checkable values.
#pragma once

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>
#include <utility>

#include "tailsweep/outputs/sweep_file.hpp"

namespace tailsweep::outputs::test {

/// Degrees per radian: file angles are degrees, engine angles rad.
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// A file path in the test temporary directory named after the running
/// test and the process (test runs of other builds share the directory),
/// removed at scope exit.
class TempFile {
 public:
  TempFile()
      : path_(std::filesystem::path(testing::TempDir()) /
              (std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) +
               "_" + std::to_string(::getpid()) + ".h5")) {}
  ~TempFile() { std::filesystem::remove(path_); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

/// RunInfo of a finished test run titled `title`: started
/// 2024-01-01T00:00:00Z, 60 s of wall time on 2 threads, seed 42, and
/// 10 trimmed and 3 no_trim jobs.
inline RunInfo test_run_info(std::string title) {
  RunInfo info;
  info.title = std::move(title);
  info.source = "tailsweep 0.1.0 (test)";
  info.spec_json = R"({"grid": "small"})";
  info.vehicle_json = R"({"m": 0.87})";
  info.build = "g++ -O2";
  info.host = "testhost";
  info.started = "2024-01-01T00:00:00Z";
  info.finished = "2024-01-01T00:01:00Z";
  info.seed = 42;
  info.threads = 2;
  info.wall_s = 60.0;
  info.job_counts = {{"trimmed", 10}, {"no_trim", 3}};
  return info;
}

}  // namespace tailsweep::outputs::test
