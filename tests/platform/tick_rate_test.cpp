// The one rule for rates on a fixed-period loop: a whole number of ticks.
#include "lauv/platform/tick_rate.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace lauv::platform {
namespace {

constexpr Duration kTick = std::chrono::milliseconds(10);

TEST(TickRate, WholeTicks) {
  EXPECT_EQ(tick_rate(50.0, kTick).ticks, 2);
  EXPECT_EQ(tick_rate(100.0, kTick).ticks, 1);
  EXPECT_EQ(tick_rate(0.5, kTick).ticks, 200);
  EXPECT_EQ(tick_rate(20.0, std::chrono::milliseconds(5)).ticks, 10);
  EXPECT_TRUE(tick_rate(50.0, kTick).ok());
}

TEST(TickRate, RefusedRatesSayWhy) {
  EXPECT_NE(tick_rate(3.0, kTick).problem.find("not a whole number of 10 ms ticks"),
            std::string::npos);
  EXPECT_NE(tick_rate(3.0, kTick).problem.find("e.g. 3.0303"), std::string::npos)
      << tick_rate(3.0, kTick).problem;
  EXPECT_NE(tick_rate(200.0, kTick).problem.find("faster than the loop"), std::string::npos);
  for (double bad : {0.0, -1.0, 1.0 / 0.0})
    EXPECT_NE(tick_rate(bad, kTick).problem.find("> 0 Hz"), std::string::npos) << bad;
  EXPECT_FALSE(tick_rate(30.0, kTick).ok());
  EXPECT_EQ(tick_rate(30.0, kTick).ticks, 0);
}

TEST(TickRate, TicksPerEventThrowsOnAnUnvalidatedRate) {
  EXPECT_EQ(ticks_per_event(10.0, kTick), 10);
  EXPECT_THROW(ticks_per_event(3.0, kTick), std::invalid_argument);
}

}  // namespace
}  // namespace lauv::platform
