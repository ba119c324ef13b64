#include "lauv/platform/cpu_time.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace lauv::platform {
namespace {

using std::chrono::milliseconds;

// Burns at least `d` of this thread's CPU time, judged by the thread's CPU
// clock read directly (not through the code under test).
void burn_cpu(Duration d) {
  const Duration start = read_clock(CLOCK_THREAD_CPUTIME_ID);
  volatile std::uint64_t sink = 0;
  while (read_clock(CLOCK_THREAD_CPUTIME_ID) - start < d)
    sink = sink + 1;
}

TEST(CpuLoad, IsExecutionOverPeriod) {
  EXPECT_DOUBLE_EQ(cpu_load(milliseconds(2), milliseconds(10)), 0.2);
  EXPECT_DOUBLE_EQ(cpu_load(milliseconds(15), milliseconds(10)), 1.5);  // an overrun
  EXPECT_DOUBLE_EQ(cpu_load(Duration{0}, milliseconds(10)), 0.0);
  EXPECT_DOUBLE_EQ(cpu_load(milliseconds(1), Duration{0}), 0.0);  // never NaN / inf
  EXPECT_DOUBLE_EQ(cpu_load(milliseconds(1), Duration{-1}), 0.0);
}

TEST(TickCpuMeter, MeasuresTheWorkOfTheTick) {
  TickCpuMeter meter(milliseconds(10));
  const MonotonicTime wall_start = MonotonicClock::now();
  meter.begin();
  burn_cpu(milliseconds(3));
  const TickCpuUsage u = meter.end();
  const Duration wall = MonotonicClock::now() - wall_start;
  EXPECT_GE(u.cpu_time, milliseconds(3));
  EXPECT_LE(u.cpu_time, wall);  // one thread cannot use more CPU than time passed
  EXPECT_DOUBLE_EQ(u.load, static_cast<double>(u.cpu_time.count()) / 10'000'000.0);
  EXPECT_EQ(meter.ticks(), 1);
  EXPECT_EQ(meter.total_cpu_time(), u.cpu_time);
  EXPECT_EQ(meter.max_cpu_time(), u.cpu_time);
}

TEST(TickCpuMeter, SleepingUsesNoCpuTime) {
  TickCpuMeter meter(milliseconds(10));
  meter.begin();
  std::this_thread::sleep_for(milliseconds(5));
  const TickCpuUsage u = meter.end();
  EXPECT_LT(u.cpu_time, milliseconds(5));
}

TEST(TickCpuMeter, TotalsMaxAndMeanLoadOverTicks) {
  TickCpuMeter meter(milliseconds(10));
  Duration sum{0};
  Duration biggest{0};
  for (Duration work : {milliseconds(1), milliseconds(3), milliseconds(2)}) {
    meter.begin();
    burn_cpu(work);
    const Duration used = meter.end().cpu_time;
    sum += used;
    if (used > biggest)
      biggest = used;
  }
  EXPECT_EQ(meter.ticks(), 3);
  EXPECT_EQ(meter.total_cpu_time(), sum);
  EXPECT_EQ(meter.max_cpu_time(), biggest);
  EXPECT_GE(biggest, milliseconds(3));
  EXPECT_DOUBLE_EQ(meter.mean_load(), static_cast<double>(sum.count()) / 30'000'000.0);
  EXPECT_DOUBLE_EQ(meter.max_load(), static_cast<double>(biggest.count()) / 10'000'000.0);
}

TEST(TickCpuMeter, NonPositivePeriodIsRefused) {
  EXPECT_THROW(TickCpuMeter(Duration{0}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(TickCpuMeter(milliseconds(1)).mean_load(), 0.0);  // no ticks yet
}

TEST(ThreadCpuTime, OfAnotherThreadCountsOnlyThatThread) {
  std::atomic<bool> burned{false};
  std::atomic<bool> release{false};
  std::thread worker([&] {
    burn_cpu(milliseconds(4));
    burned = true;
    while (!release)
      std::this_thread::sleep_for(milliseconds(1));
  });
  while (!burned)
    std::this_thread::sleep_for(milliseconds(1));
  const Result<Duration> theirs = thread_cpu_time(worker.native_handle());
  const Duration mine_before = thread_cpu_time();
  burn_cpu(milliseconds(20));  // this thread's work must not show in the worker's clock
  const Result<Duration> theirs_after = thread_cpu_time(worker.native_handle());
  release = true;
  worker.join();
  ASSERT_TRUE(theirs.ok()) << theirs.error().message;
  ASSERT_TRUE(theirs_after.ok());
  EXPECT_GE(*theirs, milliseconds(4));
  EXPECT_LT(*theirs_after - *theirs, milliseconds(20));
  EXPECT_GE(thread_cpu_time() - mine_before, milliseconds(20));
}

}  // namespace
}  // namespace lauv::platform
