// The progress line.
#include "tailsweep/jobs/progress.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace tailsweep::jobs {
namespace {

TEST(Progress, PrintsDoneTotalRateAndEtaAndAFinalLine) {
  std::ostringstream out;
  {
    Progress p(out, "points", 1000, false, std::chrono::milliseconds(20));
    p.set_detail([] { return std::string("static 1/2"); });
    p.add(250);
    p.add_failed(3);
    const std::string line = p.line();
    EXPECT_NE(line.find("3 failed"), std::string::npos) << line;
    EXPECT_NE(line.find("[static 1/2]"), std::string::npos) << line;
    EXPECT_NE(line.find("250/1000 points (25.0%)"), std::string::npos) << line;
    EXPECT_NE(line.find("points/s"), std::string::npos);
    EXPECT_NE(line.find("ETA"), std::string::npos);
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    p.add(750);
  }
  const std::string all = out.str();
  EXPECT_NE(all.find("1000/1000 points (100.0%)"), std::string::npos) << all;
  EXPECT_EQ(all.find('\r'), std::string::npos);  // plain lines when not a terminal
  EXPECT_GE(std::count(all.begin(), all.end(), '\n'), 2);
}

}  // namespace
}  // namespace tailsweep::jobs
