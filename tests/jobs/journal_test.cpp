// The run journal: records round-trip, a torn or corrupt tail is dropped.
#include "tailsweep/jobs/journal.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace tailsweep::jobs {
namespace {

namespace fs = std::filesystem;

fs::path journal_file() {
  const fs::path p = fs::temp_directory_path() / "tailsweep_journal_test.journal";
  fs::remove(p);
  return p;
}

std::vector<engine::TrimPoint> column(double thrust) {
  std::vector<engine::TrimPoint> c(3);
  for (auto& p : c) {
    p.thrust = thrust;
    p.status = engine::TrimStatus::kTrimmed;
    p.iterations = 4;
  }
  return c;
}

outputs::TransitionCase transition() {
  outputs::TransitionCase c;
  c.design = 1;
  c.objective = engine::Objective::kHoverClimb;
  c.target_value = -8;
  c.result.status = engine::TransitionStatus::kConverged;
  c.result.message = "a message";
  c.result.final_time = 2.07;
  c.result.commands = {{0.1, 0.2}, {9.0, 10.0}, 2.07};
  c.result.trajectory.time = {0.0, 1.0};
  c.result.trajectory.state = {model::State<double>{}, model::State<double>{1, 2, 3, 4, 5, 6}};
  c.result.trajectory.airspeed = {0.0, 2.2};
  return c;
}

TEST(Journal, RecordsRoundTrip) {
  const fs::path p = journal_file();
  {
    Journal j(p.string(), "{\"a\": 1}", "{\"a\": 1, \"vehicle\": {}}");
    j.append_column(7, column(5.5), "why");
    j.append_transition(2, transition());
  }
  const JournalContents c = Journal::read(p.string());
  EXPECT_EQ(c.spec_source, "{\"a\": 1}");
  ASSERT_EQ(c.columns.count(7), 1u);
  EXPECT_DOUBLE_EQ(c.columns.at(7).points[2].thrust, 5.5);
  EXPECT_EQ(c.columns.at(7).message, "why");
  ASSERT_EQ(c.transitions.count(2), 1u);
  const auto& t = c.transitions.at(2);
  EXPECT_EQ(t.result.message, "a message");
  EXPECT_EQ(t.result.trajectory.state[1][5], 6.0);
  EXPECT_EQ(t.result.commands.thrust[1], 10.0);
  EXPECT_EQ(c.discarded_bytes, 0u);
}

TEST(Journal, ATornLastRecordIsDroppedAndAppendingContinuesAfterTheIntactOnes) {
  const fs::path p = journal_file();
  {
    Journal j(p.string(), "{}", "{}");
    j.append_column(0, column(1), "");
    j.append_column(1, column(2), "");
  }
  fs::resize_file(p, fs::file_size(p) - 5);  // a kill -9 in the middle of the last write
  JournalContents c = Journal::read(p.string());
  EXPECT_EQ(c.columns.size(), 1u);
  EXPECT_GT(c.discarded_bytes, 0u);
  {
    Journal j(p.string());  // cuts the tail, appends after record 0
    j.append_column(1, column(3), "");
  }
  c = Journal::read(p.string());
  ASSERT_EQ(c.columns.size(), 2u);
  EXPECT_DOUBLE_EQ(c.columns.at(1).points[0].thrust, 3.0);
  EXPECT_EQ(c.discarded_bytes, 0u);
}

TEST(Journal, ACorruptRecordEndsTheIntactPart) {
  const fs::path p = journal_file();
  {
    Journal j(p.string(), "{}", "{}");
    j.append_column(0, column(1), "");
  }
  const auto size = fs::file_size(p);
  {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size - 12));
    f.put('\x5a');  // flips a payload byte: the checksum fails
  }
  EXPECT_TRUE(Journal::read(p.string()).columns.empty());
}

TEST(Journal, AFileThatIsNotAJournalIsRejected) {
  const fs::path p = journal_file();
  std::ofstream(p) << "not a journal";
  EXPECT_THROW(Journal::read(p.string()), std::runtime_error);
}

}  // namespace
}  // namespace tailsweep::jobs
