// The run journal: records round-trip, a torn or corrupt tail is dropped.
#include "tailsweep/jobs/journal.hpp"

#include "tailsweep/engine/result_version.hpp"

#include "tailsweep/jobs/build.hpp"

#include <zlib.h>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include <gtest/gtest.h>

namespace tailsweep::jobs {
namespace {

/// An identity for the records of these tests.
const JobId kId{0x0123456789abcdefULL, 0xfedcba9876543210ULL};

namespace fs = std::filesystem;

/// A journal path of this test in this source tree (tests run in parallel).
fs::path journal_file() {
  const fs::path p = fs::temp_directory_path() /
                     ("tailsweep_journal_test_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) +
                      "_" + std::to_string(std::hash<std::string>{}(TAILSWEEP_SOURCE_DIR)) + ".journal");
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
  engine::Trajectory& t = c.result.trajectory;
  t.time = {0.0, 1.0};
  t.state = {model::State<double>{}, model::State<double>{1, 2, 3, 4, 5, 6}};
  for (auto* v : {&t.thrust_cmd, &t.elevon_cmd, &t.thrust, &t.elevon, &t.thrust_limit, &t.alpha_in, &t.alpha_out})
    *v = {0.5, 0.5};
  t.airspeed = {0.0, 2.2};
  return c;
}

/// Overwrites the byte at `offset` of `p`.
void poke(const fs::path& p, std::uint64_t offset, unsigned char byte) {
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(offset));
  f.put(static_cast<char>(byte));
}

/// Rewrites the last record of `p` with its payload byte at `payload_offset`
/// replaced and a checksum that matches again (a valid record, a bad value).
void rewrite_last_record(const fs::path& p, std::uint64_t record_start, std::uint64_t payload_offset,
                         unsigned char byte) {
  std::vector<unsigned char> bytes;
  {
    std::ifstream in(p, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  constexpr std::size_t kHead = 4 + 1 + 8 + 8;  // magic, kind, job, length
  bytes[record_start + kHead + payload_offset] = byte;
  std::uint64_t length = 0;
  std::memcpy(&length, &bytes[record_start + 4 + 1 + 8], 8);
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, &bytes[record_start + 4], 1 + 8 + 8);
  crc = crc32(crc, &bytes[record_start + kHead], static_cast<uInt>(length));
  const auto c = static_cast<std::uint32_t>(crc);
  std::memcpy(&bytes[record_start + kHead + length], &c, 4);
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                           static_cast<std::streamsize>(bytes.size()));
}

TEST(Journal, RecordsRoundTrip) {
  const fs::path p = journal_file();
  {
    Journal j(p.string(), "{\"a\": 1}", "{\"a\": 1, \"vehicle\": {}}");
    j.append_column(7, kId, column(5.5), "why");
    j.append_transition(2, kId, transition());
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
  EXPECT_EQ(c.ids.at(7), kId);
  EXPECT_EQ(c.ids.at(2), kId);
  EXPECT_EQ(c.shard, Shard{});
  EXPECT_EQ(c.discarded_bytes, 0u);
}

TEST(Journal, TheHeaderKeepsTheShardAndResultVersion) {
  const fs::path p = journal_file();
  { Journal j(p.string(), "{}", "{}", Shard{2, 5}); }
  const JournalContents c = Journal::read(p.string());
  EXPECT_EQ(c.shard, (Shard{2, 5}));
  EXPECT_EQ(c.result_version, engine::kResultVersion);
}

TEST(Journal, ParsesTheSameBytesInMemory) {
  const fs::path p = journal_file();
  {
    Journal j(p.string(), "{}", "{}");
    j.append_column(3, kId, column(2.5), "");
  }
  std::ifstream in(p, std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const JournalContents c = Journal::parse(bytes, "memory");
  ASSERT_EQ(c.columns.count(3), 1u);
  EXPECT_DOUBLE_EQ(c.columns.at(3).points[0].thrust, 2.5);
  EXPECT_EQ(c.ids.at(3), kId);
}

TEST(Journal, ATornLastRecordIsDroppedAndAppendingContinuesAfterTheIntactOnes) {
  const fs::path p = journal_file();
  {
    Journal j(p.string(), "{}", "{}");
    j.append_column(0, kId, column(1), "");
    j.append_column(1, kId, column(2), "");
  }
  fs::resize_file(p, fs::file_size(p) - 5);  // a kill -9 in the middle of the last write
  JournalContents c = Journal::read(p.string());
  EXPECT_EQ(c.columns.size(), 1u);
  EXPECT_GT(c.discarded_bytes, 0u);
  {
    Journal j(p.string());  // cuts the tail, appends after record 0
    j.append_column(1, kId, column(3), "");
  }
  c = Journal::read(p.string());
  ASSERT_EQ(c.columns.size(), 2u);
  EXPECT_DOUBLE_EQ(c.columns.at(1).points[0].thrust, 3.0);
  EXPECT_EQ(c.discarded_bytes, 0u);
}

TEST(Journal, ADamagedRecordIsDroppedAndCountedAndTheRecordsAfterItKept) {
  const fs::path p = journal_file();
  std::uint64_t second = 0;
  {
    Journal j(p.string(), "{}", "{}");
    j.append_column(0, kId, column(1), "");
    j.sync();
    second = fs::file_size(p);
    j.append_column(1, kId, column(2), "");
    j.append_column(2, kId, column(3), "");
  }
  poke(p, second + 40, 0x5a);  // a flipped payload byte of record 1: its checksum fails
  const JournalContents c = Journal::read(p.string());
  EXPECT_EQ(c.columns.size(), 2u);
  EXPECT_EQ(c.columns.count(1), 0u);
  EXPECT_DOUBLE_EQ(c.columns.at(2).points[0].thrust, 3.0);
  EXPECT_EQ(c.dropped_records, 1u);
  EXPECT_EQ(c.discarded_bytes, 0u);
}

TEST(Journal, AValidChecksumOverAnOutOfRangeValueIsDroppedNotTrusted) {
  // Status bytes -1, 127 and the first past the last status once indexed
  // arrays out of bounds or gave wrong counts: each is refused as damaged.
  constexpr auto past_last = static_cast<unsigned char>(enum_count<engine::TrimStatus>);
  for (const unsigned char status : {static_cast<unsigned char>(0xffu), static_cast<unsigned char>(0x7fu), past_last}) {
    SCOPED_TRACE(static_cast<int>(status));
    const fs::path p = journal_file();
    std::uint64_t start = 0;
    {
      Journal j(p.string(), "{}", "{}");
      j.sync();
      start = fs::file_size(p);
      j.append_column(4, kId, column(1), "");
    }
    // Payload: u64 count, then TrimPoints; status is the last byte but padding.
    rewrite_last_record(p, start, 8 + offsetof(engine::TrimPoint, status), status);
    const JournalContents c = Journal::read(p.string());
    EXPECT_TRUE(c.columns.empty());
    EXPECT_EQ(c.dropped_records, 1u);
    EXPECT_EQ(c.discarded_bytes, 0u);
  }
  for (const unsigned char objective : {0x08u, 0xffu}) {
    const fs::path p = journal_file();
    std::uint64_t start = 0;
    {
      Journal j(p.string(), "{}", "{}");
      j.sync();
      start = fs::file_size(p);
      j.append_transition(3, kId, transition());
    }
    rewrite_last_record(p, start, 8, objective);  // after the u64 design
    EXPECT_TRUE(Journal::read(p.string()).transitions.empty()) << static_cast<int>(objective);
  }
}

TEST(Journal, TheHeaderCarriesTheLayoutAndTheBuild) {
  const fs::path p = journal_file();
  { Journal j(p.string(), "{}", "{}"); }
  EXPECT_EQ(Journal::read(p.string()).build_id, build_id());
  // A journal of the first layout (magic "TSJ1") is named as such, not as garbage.
  poke(p, 3, '1');
  try {
    Journal::read(p.string());
    ADD_FAILURE() << "read a first-layout journal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("written by an older tailsweep"), std::string::npos) << e.what();
  }
}

/// Rewrites the layout version in the header of journal `p` (the first
/// payload field of the first record), with a valid checksum.
void set_header_layout(const fs::path& p, std::uint32_t layout) {
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  constexpr std::size_t kKind = 8, kLength = 4 + 4 + 1 + 8, kPayload = kLength + 8;
  std::uint64_t length = 0;
  std::memcpy(&length, bytes.data() + kLength, sizeof length);
  std::memcpy(bytes.data() + kPayload, &layout, sizeof layout);
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + kKind), 1 + 8 + 8 + static_cast<uInt>(length));
  const auto crc32_value = static_cast<std::uint32_t>(crc);
  std::memcpy(bytes.data() + kPayload + length, &crc32_value, sizeof crc32_value);
  std::ofstream(p, std::ios::binary) << bytes;
}

TEST(Journal, AJournalOfAnotherRecordLayoutIsRefusedWithAMessage) {
  const fs::path p = journal_file();
  {
    Journal j(p.string(), "{}", "{}");
    j.append_column(0, kId, column(1), "");
  }
  ASSERT_EQ(Journal::read(p.string()).columns.size(), 1u);  // the rewrite below is what changes
  set_header_layout(p, journal_layout_version());
  ASSERT_EQ(Journal::read(p.string()).columns.size(), 1u);
  set_header_layout(p, journal_layout_version() ^ 1u);
  try {
    Journal::read(p.string());
    FAIL() << "a journal of another layout was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("written by another tailsweep build"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rerun the spec"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Journal{p.string()}, std::runtime_error);  // nor appended to
}

TEST(Journal, AFileThatIsNotAJournalIsRejected) {
  const fs::path p = journal_file();
  std::ofstream(p) << "not a journal";
  EXPECT_THROW(Journal::read(p.string()), std::runtime_error);
}

}  // namespace
}  // namespace tailsweep::jobs
