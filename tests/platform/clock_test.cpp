#include "lauv/platform/clock.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace lauv::platform {
namespace {

TEST(Clock, TimespecRoundTripKeepsNanosecondsIncludingNegative) {
  for (std::int64_t ns :
       {0LL, 1LL, 999'999'999LL, 1'000'000'000LL, 12'345'678'901LL, -1LL, -1'500'000'000LL}) {
    const timespec ts = to_timespec(Duration{ns});
    EXPECT_GE(ts.tv_nsec, 0);
    EXPECT_LT(ts.tv_nsec, 1'000'000'000);
    EXPECT_EQ(from_timespec(ts).count(), ns);
  }
}

TEST(Clock, MonotonicNeverGoesBack) {
  auto prev = MonotonicClock::now();
  for (int i = 0; i < 10000; ++i) {
    const auto t = MonotonicClock::now();
    ASSERT_GE(t, prev);
    prev = t;
  }
}

TEST(Clock, RealtimeIsAfter2020) {
  // 2020-01-01T00:00:00Z = 1577836800 s since the epoch.
  EXPECT_GT(RealtimeClock::now().time_since_epoch(), std::chrono::seconds(1577836800));
}

TEST(SimulatedClock, MovesOnlyWhenTold) {
  SimulatedClock clock(MonotonicTime{Duration{100}});
  EXPECT_EQ(clock.now().time_since_epoch().count(), 100);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(clock.now().time_since_epoch().count(), 100);
  clock.advance(Duration{50});
  EXPECT_EQ(clock.now().time_since_epoch().count(), 150);
  clock.advance(Duration{-20});  // ignored
  EXPECT_EQ(clock.now().time_since_epoch().count(), 150);
  clock.advance_to(MonotonicTime{Duration{120}});  // earlier: ignored
  EXPECT_EQ(clock.now().time_since_epoch().count(), 150);
  clock.advance_to(MonotonicTime{Duration{1000}});
  EXPECT_EQ(clock.now().time_since_epoch().count(), 1000);
}

}  // namespace
}  // namespace lauv::platform
