// The progress line: counts, ETA weighted by each kind's cost, 80 columns,
// plain lines when not a terminal.
#include "tailsweep/jobs/progress.hpp"

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

namespace tailsweep::jobs {
namespace {

using namespace std::chrono_literals;

TEST(Progress, PrintsDoneTotalRateAndEtaAndAFinalLine) {
  std::ostringstream out;
  {
    Progress p(out, "points", {{"points", 1000}}, 1, false, 20ms);
    p.add(0, 250, 1.0);
    p.add_failed(3);
    const std::string line = p.line();
    EXPECT_NE(line.find("3 failed"), std::string::npos) << line;
    EXPECT_NE(line.find("250/1000 points (25.0%)"), std::string::npos) << line;
    EXPECT_NE(line.find("points/s"), std::string::npos) << line;
    EXPECT_NE(line.find("ETA"), std::string::npos) << line;
    std::this_thread::sleep_for(60ms);
    p.add(0, 750, 1.0);
  }
  const std::string all = out.str();
  EXPECT_NE(all.find("1000/1000 points (100.0%)"), std::string::npos) << all;
  EXPECT_EQ(all.find('\r'), std::string::npos);  // one plain line per period when not a terminal
  EXPECT_GE(std::count(all.begin(), all.end(), '\n'), 2);
}

TEST(Progress, EtaWeightsEachKindByItsMeasuredCost) {
  std::ostringstream out;
  Progress p(out, "jobs", {{"transitions", 10}, {"static", 100}}, 2, false, 1h);
  EXPECT_LT(p.eta_s(), 0);  // nothing measured yet
  p.add(0, 2, 2 * 4.0);    // transitions: 4 s each
  // Static jobs not yet measured cost as the cheapest measured kind.
  EXPECT_DOUBLE_EQ(p.eta_s(), (8 * 4.0 + 100 * 4.0) / 2);
  p.add(1, 10, 10 * 0.01);  // static: 10 ms each
  // 8 transitions of 4 s and 90 static jobs of 10 ms on 2 workers, not
  // (108 jobs) x (mean of all jobs so far).
  EXPECT_DOUBLE_EQ(p.eta_s(), (8 * 4.0 + 90 * 0.01) / 2);
  p.add_reloaded(1, 50);  // reloaded jobs count as done, not as cost samples
  EXPECT_DOUBLE_EQ(p.eta_s(), (8 * 4.0 + 40 * 0.01) / 2);
  EXPECT_NE(p.line().find("[transitions 2/10, static 60/100]"), std::string::npos) << p.line();
}

TEST(Progress, TheLineFitsEightyColumnsWithHugeCounts) {
  std::ostringstream out;
  Progress p(out, "jobs", {{"transitions", 999'999'999}, {"static", 9'999'999'999}}, 64, false, 1h);
  p.add(0, 123'456'789, 1e6);
  p.add(1, 1'234'567'890, 1e3);
  p.add_failed(987'654'321);
  const std::string line = p.line();
  EXPECT_LE(line.size(), kProgressWidth) << line;
  EXPECT_NE(line.find("ETA"), std::string::npos) << line;
  EXPECT_NE(line.find("987654321 failed"), std::string::npos) << line;
}

TEST(Progress, ATerminalLineIsRedrawnInPlaceAndPadded) {
  std::ostringstream out;
  {
    Progress p(out, "points", {{"points", 10}}, 1, true, 10ms);
    std::this_thread::sleep_for(40ms);
    p.add(0, 10, 0.1);
  }
  const std::string all = out.str();
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 1) << all;  // the final line only
  EXPECT_GE(std::count(all.begin(), all.end(), '\r'), 1) << all;
  for (std::size_t start = all.find('\r'); start != std::string::npos; start = all.find('\r', start + 1)) {
    const std::size_t end = all.find_first_of("\r\n", start + 1);
    EXPECT_EQ(end - start - 1, kProgressWidth);  // each redraw covers the last one
  }
}

}  // namespace
}  // namespace tailsweep::jobs
