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
  EXPECT_NE(tick_rate(3.0, kTick).problem.find("2.5 Hz (40 ticks) or 3.125 Hz (32 ticks)"),
            std::string::npos)
      << tick_rate(3.0, kTick).problem;
  EXPECT_NE(tick_rate(200.0, kTick).problem.find("faster than the loop"), std::string::npos);
  for (double bad : {0.0, -1.0, 1.0 / 0.0})
    EXPECT_NE(tick_rate(bad, kTick).problem.find("> 0 Hz"), std::string::npos) << bad;
  EXPECT_FALSE(tick_rate(30.0, kTick).ok());
  EXPECT_EQ(tick_rate(30.0, kTick).ticks, 0);
}

// A suggestion passes when it is typed back (3.0303 Hz, which 100 Hz / 33
// prints as, would not).
TEST(TickRate, EverySuggestedRateIsAccepted) {
  for (double bad : {3.0, 3.0303, 7.0, 13.0, 0.3, 45.0, 99.0}) {
    const std::string near = nearest_whole_tick_rates(bad, kTick);
    ASSERT_FALSE(near.empty()) << bad;
    for (std::size_t at = 0; (at = near.find(" Hz", at)) != std::string::npos; at += 3) {
      const std::size_t start = near.rfind(' ', at - 1) + 1;
      const double suggested = std::stod(near.substr(start, at - start));
      EXPECT_TRUE(tick_rate(suggested, kTick).ok()) << bad << " Hz: " << near;
      EXPECT_NE(suggested, bad);
    }
  }
  EXPECT_NE(nearest_whole_tick_rates(3.0, kTick).find(" or "), std::string::npos);
}

TEST(TickRate, TicksPerEventThrowsOnAnUnvalidatedRate) {
  EXPECT_EQ(ticks_per_event(10.0, kTick), 10);
  EXPECT_THROW(ticks_per_event(3.0, kTick), std::invalid_argument);
}

}  // namespace
}  // namespace lauv::platform
