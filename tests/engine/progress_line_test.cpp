// The progress line: no rate ("--", not 0) before one is measured, the time left from the
// estimated steps left and the measured rate, "~" where the steps left are a guess.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "engine/progress_line.h"

namespace gouge {
namespace {

std::string printed(ProgressLine& line, std::int64_t step, std::int64_t steps_left, bool estimated) {
  ::testing::internal::CaptureStderr();
  line.update("shear", step, 100, steps_left, estimated, true);
  return ::testing::internal::GetCapturedStderr();
}

TEST(ProgressLine, NoRateBeforeOneIsMeasuredThenTheTimeLeftFromIt) {
  ProgressLine line(true);
  const std::string first = printed(line, 0, 100000, true);
  EXPECT_NE(first.find("-- particle-steps/s"), std::string::npos) << first;
  EXPECT_NE(first.find("left --:--"), std::string::npos) << first;
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string second = printed(line, 1000, 1000 * 60 * 5, true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // 1000 steps of 100 particles in `seconds`; 300 000 steps left take 300 x `seconds`.
  const int left = static_cast<int>(300.0 * seconds);
  EXPECT_EQ(second.find("-- particle-steps/s"), std::string::npos) << second;
  const auto at = second.find("left ~");
  ASSERT_NE(at, std::string::npos) << second;
  const int minutes = std::stoi(second.substr(at + 6)), secs = std::stoi(second.substr(second.find(':', at) + 1));
  EXPECT_NEAR(minutes * 60 + secs, left, 0.1 * left + 2) << second;
  // known steps left: no "~"
  const std::string third = printed(line, 2000, 1000, false);
  EXPECT_EQ(third.find("left ~"), std::string::npos) << third;
  EXPECT_NE(third.find("left 0:0"), std::string::npos) << third;
}

}  // namespace
}  // namespace gouge
