#include "lauv/platform/periodic_timer.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace lauv::platform {
namespace {

using std::chrono::microseconds;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr Duration kPeriod = milliseconds(10);
// An odd start, so any rounding of start or period would show.
const MonotonicTime kStart{seconds(1000) + Duration{3}};

struct SimulatedLoop {
  SimulatedClock clock{kStart};
  SimulatedTimeSource source{clock};
};

TEST(PeriodicTimer, DeadlinesAreExactMultiplesOfThePeriodDespiteLateness) {
  SimulatedLoop sim;
  PeriodicTimer timer(sim.source, kPeriod);
  EXPECT_EQ(timer.start(), kStart);
  sim.source.set_wake_lateness(microseconds(37));  // every wake-up 37 us late
  for (std::int64_t k = 1; k <= 1000; ++k) {
    const TickInfo t = timer.wait_next();
    ASSERT_EQ(t.index, k);
    // By hand: start + k * 10 ms, in nanoseconds.
    ASSERT_EQ(t.deadline.time_since_epoch().count(), 1'000'000'000'003LL + k * 10'000'000LL);
    ASSERT_EQ(t.woke_at, t.deadline + microseconds(37));
    ASSERT_EQ(t.latency, microseconds(37));
    ASSERT_FALSE(t.overrun);
    ASSERT_EQ(t.missed_deadlines, 0);
    sim.clock.advance(milliseconds(2));  // the tick's work
  }
  // A relative sleep would have drifted by 1000 * 37 us; this one did not.
  EXPECT_EQ(sim.clock.now(), kStart + 1000 * kPeriod + microseconds(37) + milliseconds(2));
  EXPECT_EQ(timer.ticks(), 1000);
  EXPECT_EQ(timer.missed_deadlines(), 0);
}

TEST(PeriodicTimer, SkipPolicyDropsPassedDeadlinesAndKeepsThePhase) {
  SimulatedLoop sim;
  PeriodicTimer timer(sim.source, kPeriod, OverrunPolicy::kSkipMissed);
  for (int k = 1; k <= 3; ++k)
    ASSERT_EQ(timer.wait_next().index, k);
  // Tick 3 woke at start + 30 ms and works 25 ms: deadlines 40 and 50 pass.
  sim.clock.advance(milliseconds(25));
  const TickInfo t = timer.wait_next();
  EXPECT_TRUE(t.overrun);
  EXPECT_EQ(t.index, 6);
  EXPECT_EQ(t.deadline, kStart + milliseconds(60));
  EXPECT_EQ(t.skipped_periods, 2);
  EXPECT_EQ(t.missed_deadlines, 2);
  EXPECT_EQ(t.latency, Duration{0});
  const TickInfo next = timer.wait_next();
  EXPECT_EQ(next.index, 7);
  EXPECT_EQ(next.deadline, kStart + milliseconds(70));
  EXPECT_FALSE(next.overrun);
  EXPECT_EQ(next.skipped_periods, 0);
  EXPECT_EQ(timer.missed_deadlines(), 2);
  EXPECT_EQ(timer.overruns(), 1);
  EXPECT_EQ(timer.ticks(), 5);
}

TEST(PeriodicTimer, WorkEndingExactlyAtTheDeadlineIsNotAMiss) {
  SimulatedLoop sim;
  PeriodicTimer timer(sim.source, kPeriod);
  timer.wait_next();           // woke at start + 10 ms
  sim.clock.advance(kPeriod);  // work ends at start + 20 ms, deadline 2 exactly
  const TickInfo t = timer.wait_next();
  EXPECT_EQ(t.index, 2);
  EXPECT_FALSE(t.overrun);
  EXPECT_EQ(t.latency, Duration{0});
  sim.clock.advance(kPeriod + Duration{1});  // one nanosecond past deadline 3
  const TickInfo late = timer.wait_next();
  EXPECT_TRUE(late.overrun);
  EXPECT_EQ(late.index, 4);
  EXPECT_EQ(late.missed_deadlines, 1);
}

TEST(PeriodicTimer, CatchUpPolicyReplaysPassedTicksBackToBack) {
  SimulatedLoop sim;
  PeriodicTimer timer(sim.source, kPeriod, OverrunPolicy::kCatchUp);
  for (int k = 1; k <= 3; ++k)
    ASSERT_EQ(timer.wait_next().index, k);
  const std::int64_t sleeps_before = sim.source.sleeps();
  sim.clock.advance(milliseconds(25));  // now start + 55 ms

  const TickInfo t4 = timer.wait_next();
  EXPECT_EQ(t4.index, 4);
  EXPECT_TRUE(t4.overrun);
  EXPECT_EQ(t4.woke_at, kStart + milliseconds(55));
  EXPECT_EQ(t4.latency, milliseconds(15));
  EXPECT_EQ(t4.missed_deadlines, 1);
  EXPECT_EQ(t4.skipped_periods, 0);

  sim.clock.advance(milliseconds(1));  // tick 4's work: now start + 56 ms
  const TickInfo t5 = timer.wait_next();
  EXPECT_EQ(t5.index, 5);
  EXPECT_TRUE(t5.overrun);
  EXPECT_EQ(t5.latency, milliseconds(6));
  EXPECT_EQ(sim.source.sleeps(), sleeps_before);  // neither late tick slept

  const TickInfo t6 = timer.wait_next();  // caught up: sleeps to start + 60 ms
  EXPECT_EQ(t6.index, 6);
  EXPECT_FALSE(t6.overrun);
  EXPECT_EQ(t6.woke_at, kStart + milliseconds(60));
  EXPECT_EQ(sim.source.sleeps(), sleeps_before + 1);
  EXPECT_EQ(timer.missed_deadlines(), 2);
  EXPECT_EQ(timer.overruns(), 2);
}

TEST(PeriodicTimer, LateWakeUpByMoreThanAPeriodSkipsOnTheNextCall) {
  SimulatedLoop sim;
  PeriodicTimer timer(sim.source, kPeriod);
  sim.source.set_wake_lateness(milliseconds(25));  // the OS wakes us 2.5 periods late
  const TickInfo t1 = timer.wait_next();
  EXPECT_EQ(t1.index, 1);
  EXPECT_EQ(t1.latency, milliseconds(25));  // woke at start + 35 ms
  sim.source.set_wake_lateness(Duration{0});
  const TickInfo t = timer.wait_next();  // deadlines 20 and 30 have passed
  EXPECT_EQ(t.index, 4);
  EXPECT_EQ(t.deadline, kStart + milliseconds(40));
  EXPECT_EQ(t.skipped_periods, 2);
}

TEST(PeriodicTimer, RestartBeginsANewScheduleAndFutureStartIsHonoured) {
  SimulatedLoop sim;
  PeriodicTimer timer(sim.source, kPeriod, OverrunPolicy::kSkipMissed, kStart + seconds(1));
  const TickInfo first = timer.wait_next();
  EXPECT_EQ(first.index, 1);
  EXPECT_EQ(first.deadline, kStart + seconds(1) + kPeriod);
  const MonotonicTime again = sim.clock.now() + milliseconds(3);
  timer.restart(again);
  EXPECT_EQ(timer.ticks(), 0);
  const TickInfo t = timer.wait_next();
  EXPECT_EQ(t.index, 1);
  EXPECT_EQ(t.deadline, again + kPeriod);
}

TEST(PeriodicTimer, NonPositivePeriodIsRefused) {
  SimulatedLoop sim;
  EXPECT_THROW(PeriodicTimer(sim.source, Duration{0}), std::invalid_argument);
  EXPECT_THROW(PeriodicTimer(sim.source, Duration{-5}), std::invalid_argument);
}

TEST(SimulatedTimeSource, SleepingToThePastOnlyAddsLateness) {
  SimulatedClock clock{kStart};
  SimulatedTimeSource source{clock};
  source.sleep_until(kStart - seconds(1));
  EXPECT_EQ(clock.now(), kStart);
  source.set_wake_lateness(microseconds(5));
  source.sleep_until(kStart - seconds(1));
  EXPECT_EQ(clock.now(), kStart + microseconds(5));
  source.set_wake_lateness(Duration{-9});  // treated as 0
  source.sleep_until(kStart + seconds(1));
  EXPECT_EQ(clock.now(), kStart + seconds(1));
}

// The real clock: only the schedule is checked, never how late the machine is.
TEST(PeriodicTimerRealClock, DeadlinesAreStartPlusIndexTimesPeriod) {
  MonotonicTimeSource source;
  const Duration period = milliseconds(2);
  PeriodicTimer timer(source, period);
  std::int64_t last = 0;
  for (int i = 0; i < 5; ++i) {
    const TickInfo t = timer.wait_next();
    EXPECT_GT(t.index, last);  // may skip on a loaded machine, never repeats
    last = t.index;
    EXPECT_EQ(t.deadline, timer.start() + t.index * period);
    EXPECT_GE(t.woke_at, t.deadline);  // an absolute sleep never returns early
    EXPECT_EQ(t.latency, t.woke_at - t.deadline);
  }
}

extern "C" void ignore_signal(int) {}

TEST(MonotonicTimeSource, SignalsDoNotCutTheSleepShort) {
  struct sigaction sa {};
  sa.sa_handler = ignore_signal;  // a handler, no SA_RESTART: clock_nanosleep returns EINTR
  struct sigaction old {};
  ASSERT_EQ(sigaction(SIGUSR1, &sa, &old), 0);

  MonotonicTimeSource source;
  std::atomic<bool> done{false};
  std::atomic<bool> started{false};
  MonotonicTime target{};
  MonotonicTime returned{};
  std::thread sleeper([&] {
    target = source.now() + milliseconds(50);
    started = true;
    source.sleep_until(target);
    returned = source.now();
    done = true;
  });
  while (!started)
    std::this_thread::yield();
  while (!done) {
    pthread_kill(sleeper.native_handle(), SIGUSR1);
    std::this_thread::sleep_for(milliseconds(1));
  }
  sleeper.join();
  sigaction(SIGUSR1, &old, nullptr);
  EXPECT_GE(returned, target);
}

}  // namespace
}  // namespace lauv::platform
