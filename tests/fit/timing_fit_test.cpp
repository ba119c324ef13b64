// The timing fit on synthetic streams whose rate, phase, dropouts, DDS
// losses and latencies are set here, and the hand-over placed from a
// synthetic sim clock as the daemon's publisher writes it.
#include "lauv/fit/timing_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "lauv/fit/hand_over.hpp"

namespace lauv::fit {
namespace {

constexpr std::int64_t kTick = 10'000'000;  // 10 ms

TEST(TimingFit, RatePhaseDropoutLossesAndLatency) {
  // 20 Hz (5 ticks) from tick 3; every 10th sample not published (device
  // dropout, no seq gap), every 25th published but lost (a seq gap).
  std::vector<TimedSample> s;
  std::uint64_t seq = 0;
  const std::int64_t latencies_us[4] = {2000, 12000, 2000, 7500};
  for (int i = 0; i < 1000; ++i) {
    if (i % 10 == 9)
      continue;
    ++seq;
    if (i % 25 == 24)
      continue;
    const std::int64_t stamp = (3 + 5 * i) * kTick;
    s.push_back({stamp, seq, stamp + latencies_us[i % 4] * 1000 + 300});
  }
  const std::size_t received = s.size();
  std::reverse(s.begin(), s.end());  // any order
  const TimingFit f = fit_timing(s, kTick);
  EXPECT_EQ(f.period_ns, 5 * kTick);
  EXPECT_FALSE(f.period_estimated);
  ASSERT_TRUE(f.phase_ticks);
  EXPECT_EQ(*f.phase_ticks, 3);
  EXPECT_EQ(f.received, received);
  // Samples 0..999 span the stamps but 999 (i % 10 == 9) is missing: 0..998.
  EXPECT_EQ(f.expected, 999u);
  std::uint64_t lost = 0, dropped = 0;
  for (int i = 0; i < 999; ++i) {
    dropped += i % 10 == 9 ? 1 : 0;
    lost += (i % 10 != 9 && i % 25 == 24) ? 1 : 0;
  }
  EXPECT_EQ(f.transport_lost, lost);
  EXPECT_DOUBLE_EQ(f.dropout, static_cast<double>(dropped) / 999.0);
  EXPECT_EQ(f.latency.min_ns, 2'000'300);  // 300 ns above the µs: latency_s is rounded down
  EXPECT_EQ(f.latency.max_ns, 12'000'300);
  EXPECT_EQ(f.latency.base_us, 2000);
  ASSERT_EQ(f.latency.bins.size(), 3u);
  EXPECT_EQ(f.latency.bins.begin()->first, 0);
  EXPECT_EQ(f.latency.bins.rbegin()->first, 10000);
  EXPECT_TRUE(f.latency.bins.count(5500));

  std::ostringstream hist;
  write_latency_histogram(hist, f.latency, "two\nlines");
  EXPECT_EQ(hist.str().rfind("# two\n# lines\n# latency_us count", 0), 0u) << hist.str();
  EXPECT_NE(hist.str().find("\n0 "), std::string::npos);
  const std::string yaml = timing_yaml(f, 2, "h.hist", true);
  EXPECT_NE(yaml.find("    rate_hz: 20\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("    phase_ticks: 3\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("    latency_s: 0.002\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("    histogram: h.hist\n"), std::string::npos) << yaml;
}

TEST(TimingFit, RatesThatAreNotWholeHertzArePeriods) {
  std::vector<TimedSample> s;
  for (int i = 0; i < 10; ++i)
    s.push_back({3'000'000'000LL * i, static_cast<std::uint64_t>(i + 1), std::nullopt});
  const TimingFit f = fit_timing(s, kTick);
  EXPECT_EQ(f.period_ns, 3'000'000'000LL);
  EXPECT_NE(timing_yaml(f, 0, "x", true).find("  period_s: 3\n"), std::string::npos);
}

TEST(TimingFit, StampsOfRealDriversGiveTheMedianInWholeTicks) {
  std::vector<TimedSample> s;
  std::int64_t t = 1'700'000'000'000'000'000LL;
  for (int i = 0; i < 200; ++i) {
    t += 20'000'000 + ((i * 7919) % 401 - 200) * 1000;  // 20 ms ± 0.2 ms, all different
    s.push_back({t, static_cast<std::uint64_t>(i + 1), t + 3'000'000});
  }
  const TimingFit f = fit_timing(s, kTick);
  EXPECT_TRUE(f.period_estimated);
  EXPECT_EQ(f.period_ns, 2 * kTick);
  EXPECT_NE(timing_yaml(f, 0, "x", false).find("phase_ticks: 0  # wall-clock"), std::string::npos);
  EXPECT_THROW(fit_timing({s[0]}, kTick), std::invalid_argument);
}

// The LBL's report: a message per transponder heard, all with the report's
// stamp. Ten pings of two beacons, one reply lost and one whole ping lost:
// the dropout counts reports (1 of 11), not messages.
TEST(TimingFit, ReportsOfSeveralMessagesCountAsOneSample) {
  std::vector<TimedSample> s;
  std::uint64_t seq = 0;
  for (int ping = 0; ping < 11; ++ping) {
    if (ping == 6)
      continue;  // nothing heard
    const std::int64_t report = 3'000'000'000LL * ping + 2'050'000'000LL;
    for (int beacon = 0; beacon < (ping == 3 ? 1 : 2); ++beacon)
      s.push_back({report, ++seq, report + 25'000'000});
  }
  const TimingFit f = fit_timing(s, kTick);
  EXPECT_EQ(f.period_ns, 3'000'000'000LL);
  EXPECT_EQ(f.stamps, 10u);
  EXPECT_EQ(f.expected, 11u);
  EXPECT_NEAR(f.dropout, 1.0 / 11.0, 1e-12);
  EXPECT_EQ(f.latency.min_ns, 25'000'000);
}

TEST(TimingFit, StampsThatCannotBeFittedAreRefusedNotOverflowed) {
  const std::int64_t huge = std::numeric_limits<std::int64_t>::max() - 5;
  EXPECT_THROW(fit_timing({{0, 1, std::nullopt}, {huge, 2, std::nullopt}}, kTick),
               std::invalid_argument);
  EXPECT_THROW(fit_timing({{0, 1, huge}, {10'000'000, 2, std::nullopt}}, kTick),
               std::invalid_argument);
  EXPECT_THROW(fit_timing({{7, 1, std::nullopt}, {7, 2, std::nullopt}}, kTick),
               std::invalid_argument);  // one stamp: no rate
}

RecordedClock clock_at(std::int64_t tick, std::int64_t wall, RecordedRunMode mode) {
  RecordedClock c;
  c.header.sim_time_ns = tick * kTick;
  c.header.wall_time_ns = wall;
  c.tick = tick;
  c.period_ns = kTick;
  c.mode = mode;
  return c;
}

RecordedHeader sample(std::int64_t stamp, std::int64_t wall) {
  RecordedHeader h;
  h.sim_time_ns = stamp;
  h.wall_time_ns = wall;
  return h;
}

TEST(HandOver, FastModeSamplesBelongToTheMarkThatWroteThem) {
  // Ticks 1..5 written at wall 1000, 2000, ... µs apart from the sim's 10 ms;
  // tick 4's clock sample is missing.
  std::vector<RecordedClock> clocks;
  for (std::int64_t k : {1, 2, 3, 5})
    clocks.push_back(clock_at(k, k * 1000, RecordedRunMode::kFast));
  const HandOverClock c(clocks);
  EXPECT_EQ(c.basis(), HandOverBasis::kAtMarks);
  EXPECT_EQ(c.resolution_ns(), kTick);
  EXPECT_EQ(c.lost_clocks(), 1);
  using P = HandOverClock::Placement;
  // Written just before tick 3's clock sample: handed over at t_3 exactly.
  const auto a = c.hand_over(sample(kTick, 2990));
  EXPECT_EQ(a.placement, P::kPlaced);
  EXPECT_EQ(a.ns, 3 * kTick);
  EXPECT_EQ(c.hand_over(sample(0, 4500)).placement, P::kUnresolved);  // tick 4 or 5?
  EXPECT_EQ(c.hand_over(sample(0, 500)).placement, P::kUnresolved);   // before the first
  EXPECT_EQ(c.hand_over(sample(0, 5001)).placement, P::kAfterLastClock);
}

TEST(HandOver, RealtimeInterpolatesBetweenMarksAndNoClockMeansWallTime) {
  // Realtime: sim and wall advance together, 10 ms per tick; tick 3's mark
  // comes 20 ms late (a stall of the loop).
  std::vector<RecordedClock> clocks;
  for (std::int64_t k = 1; k <= 2; ++k)
    clocks.push_back(clock_at(k, 5'000'000'000 + k * kTick, RecordedRunMode::kRealtime));
  clocks.push_back(clock_at(3, 5'000'000'000 + 5 * kTick, RecordedRunMode::kRealtime));
  const HandOverClock c(clocks);
  EXPECT_EQ(c.basis(), HandOverBasis::kInterpolated);
  EXPECT_EQ(c.resolution_ns(), 0);
  // Written 4 ms of wall time before tick 3's clock: 4 ms before t_3.
  const auto a = c.hand_over(sample(0, clocks[2].header.wall_time_ns - 4'000'000));
  EXPECT_EQ(a.ns, 3 * kTick - 4'000'000);
  // 29 ms of wall before it, in the stall: not before the previous mark.
  const auto b = c.hand_over(sample(0, clocks[1].header.wall_time_ns + 1'000'000));
  EXPECT_EQ(b.ns, 2 * kTick);

  const HandOverClock none({});
  EXPECT_EQ(none.basis(), HandOverBasis::kWallClock);
  EXPECT_EQ(none.hand_over(sample(5, 1234)).ns, 1234);
}

}  // namespace
}  // namespace lauv::fit
