#include "lauv/platform/rt_thread.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <latch>
#include <string>
#include <thread>
#include <vector>

#include "unprivileged_child.hpp"

namespace lauv::platform {
namespace {

using ::testing::HasSubstr;

ThreadConfig fifo(int priority) {
  ThreadConfig c;
  c.name = "lauv-test";
  c.policy = SchedPolicy::kFifo;
  c.priority = priority;
  return c;
}

TEST(RtThreadConfig, FifoPriorityAboveRangeIsRefusedWithTheRange) {
  const Status s = check_thread_config(fifo(100));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
  // Linux real-time priorities are 1..99 (sched(7)).
  EXPECT_THAT(s.error().message, HasSubstr("priority 100 is out of range for SCHED_FIFO"));
  EXPECT_THAT(s.error().message, HasSubstr("1..99"));
  auto t = RtThread::start(fifo(100), [] {});
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().code, ErrorCode::kInvalidArgument);
}

TEST(RtThreadConfig, FifoPriorityZeroAndOtherWithPriorityAreRefused) {
  EXPECT_FALSE(check_thread_config(fifo(0)).ok());
  ThreadConfig other;
  other.priority = 5;
  const Status s = check_thread_config(other);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error().message, HasSubstr("SCHED_OTHER: allowed 0..0"));
}

TEST(RtThreadConfig, NameLongerThanFifteenBytesIsRefused) {
  ThreadConfig c;
  c.name = "0123456789abcdef";  // 16 bytes
  const Status s = check_thread_config(c);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error().message, HasSubstr("at most 15"));
  c.name = "0123456789abcde";  // 15 bytes
  EXPECT_TRUE(check_thread_config(c).ok());
}

TEST(RtThreadConfig, CpuOutsideTheAllowedSetIsRefused) {
  ThreadConfig c;
  for (int cpu : {-1, CPU_SETSIZE, CPU_SETSIZE - 1}) {
    c.cpus = {cpu};
    const Status s = check_thread_config(c);
    ASSERT_FALSE(s.ok()) << cpu;
    EXPECT_THAT(s.error().message, HasSubstr("is not in this process's allowed CPU set"));
  }
}

TEST(RtThreadConfig, TooSmallStackIsRefused) {
  ThreadConfig c;
  c.stack_size = 4096;
  EXPECT_FALSE(check_thread_config(c).ok());
}

// Everything the kernel refuses, for real: no CAP_SYS_NICE and RLIMIT_RTPRIO 0.
TEST(RtThreadPrivileges, FifoWithoutCapabilityOrRlimitIsRefusedSayingWhatToDo) {
  const auto child = test_support::run_unprivileged({{RLIMIT_RTPRIO, 0}}, [] {
    auto t = RtThread::start(fifo(10), [] {});
    if (t.ok())
      return std::string("UNEXPECTED: thread created");
    std::string out = std::to_string(static_cast<int>(t.error().code)) + "|" + t.error().message;
    const Status applied = apply_to_calling_thread(fifo(10));
    out += "|apply:" + (applied.ok() ? std::string("ok") : applied.error().message);
    return out;
  });
  ASSERT_TRUE(child.exited_normally) << child.output;
  ASSERT_THAT(child.output, ::testing::Not(HasSubstr("SETUP:"))) << child.output;
  ASSERT_THAT(child.output, ::testing::Not(HasSubstr("UNEXPECTED"))) << child.output;
  const std::string code = std::to_string(static_cast<int>(ErrorCode::kPermissionDenied));
  EXPECT_EQ(child.output.rfind(code + "|", 0), 0U) << child.output;
  // What was refused ...
  EXPECT_THAT(child.output, HasSubstr("cannot use SCHED_FIFO priority 10 for thread 'lauv-test'"));
  EXPECT_THAT(child.output, HasSubstr("EPERM"));
  // ... why ...
  EXPECT_THAT(child.output, HasSubstr("RLIMIT_RTPRIO is 0"));
  EXPECT_THAT(child.output, HasSubstr("lacks CAP_SYS_NICE"));
  // ... and what to do.
  EXPECT_THAT(child.output, HasSubstr("LimitRTPRIO=10"));
  EXPECT_THAT(child.output, HasSubstr("setcap cap_sys_nice+ep"));
  // The same for the calling thread.
  EXPECT_THAT(child.output, HasSubstr("|apply:cannot use SCHED_FIFO priority 10"));
}

// An unprivileged process may use real-time priorities up to RLIMIT_RTPRIO.
TEST(RtThreadPrivileges, RlimitRtprioAllowsUpToItsValueWithoutCapability) {
  rlimit hard{};
  getrlimit(RLIMIT_RTPRIO, &hard);
  if (hard.rlim_max != RLIM_INFINITY && hard.rlim_max < 20) {
    GTEST_SKIP() << "the hard RLIMIT_RTPRIO is " << hard.rlim_max
                 << " and cannot be raised to 20 here (needs CAP_SYS_RESOURCE)";
  }
  const auto child = test_support::run_unprivileged({{RLIMIT_RTPRIO, 20}}, [] {
    auto low = RtThread::start(fifo(10), [] {});
    auto high = RtThread::start(fifo(30), [] {});
    return std::string(low.ok() ? "low:ok" : "low:" + low.error().message) + "|" +
           (high.ok() ? "high:ok" : "high:" + high.error().message);
  });
  ASSERT_TRUE(child.exited_normally) << child.output;
  EXPECT_THAT(child.output, HasSubstr("low:ok"));
  EXPECT_THAT(child.output, HasSubstr("RLIMIT_RTPRIO is 20 (below the requested priority 30)"));
}

TEST(RtThread, CreatedThreadHasThePolicyPriorityAffinityAndName) {
  ThreadConfig c = fifo(10);
  c.name = "lauv-rt-check";
  c.cpus = {0};
  std::latch release(1);
  auto thread = RtThread::start(c, [&] { release.wait(); });
  if (!thread.ok() && thread.error().code == ErrorCode::kPermissionDenied) {
    GTEST_SKIP() << "not permitted here: " << thread.error().message;
  }
  ASSERT_TRUE(thread.ok()) << thread.error().message;
  const pthread_t h = thread->native_handle();

  int policy = -1;
  sched_param param{};
  ASSERT_EQ(pthread_getschedparam(h, &policy, &param), 0);
  EXPECT_EQ(policy, SCHED_FIFO);
  EXPECT_EQ(param.sched_priority, 10);

  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(pthread_getaffinity_np(h, sizeof set, &set), 0);
  EXPECT_EQ(CPU_COUNT(&set), 1);
  EXPECT_TRUE(CPU_ISSET(0, &set));

  char name[32] = {};
  ASSERT_EQ(pthread_getname_np(h, name, sizeof name), 0);
  EXPECT_STREQ(name, "lauv-rt-check");

  release.count_down();
  thread->join();
  EXPECT_FALSE(thread->joinable());
}

TEST(RtThread, OtherPolicyThreadCreatedFromAnyThreadIsSchedOther) {
  ThreadConfig c;
  c.name = "lauv-other";
  int policy = -1;
  sched_param param{};
  param.sched_priority = -1;
  auto thread = RtThread::start(c, [&] { pthread_getschedparam(pthread_self(), &policy, &param); });
  ASSERT_TRUE(thread.ok()) << thread.error().message;
  thread->join();
  EXPECT_EQ(policy, SCHED_OTHER);
  EXPECT_EQ(param.sched_priority, 0);
}

// Counts the pages of [from, to) that are not resident, by mincore(2).
std::size_t non_resident_pages(std::uintptr_t from, std::uintptr_t to) {
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  from = (from + page - 1) / page * page;  // whole pages inside the range
  to = to / page * page;
  if (to <= from)
    return 0;
  std::vector<unsigned char> vec((to - from) / page);
  if (mincore(reinterpret_cast<void*>(from), to - from, vec.data()) != 0)
    return vec.size();
  std::size_t missing = 0;
  for (unsigned char v : vec)
    missing += (v & 1) ? 0 : 1;
  return missing;
}

// Pages of stack between the low end + 2 margins and a page below the caller's
// frame: the span prefaulting must have touched, with room to spare.
struct StackProbe {
  std::size_t pages = 0;
  std::size_t missing = 0;
};

StackProbe probe_stack_below_frame() {
  pthread_attr_t attr;
  pthread_getattr_np(pthread_self(), &attr);
  void* low = nullptr;
  std::size_t size = 0;
  pthread_attr_getstack(&attr, &low, &size);
  pthread_attr_destroy(&attr);
  const auto frame = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));
  const auto from = reinterpret_cast<std::uintptr_t>(low) + 2 * kStackPrefaultMargin;
  const auto to = frame - 4096;
  StackProbe p;
  if (to <= from)
    return p;
  p.pages = (to - from) / static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  p.missing = non_resident_pages(from, to);
  return p;
}

TEST(RtThread, StackIsPrefaultedOnlyWhenAsked) {
  ThreadConfig c;
  c.stack_size = 1024 * 1024;
  StackProbe prefaulted;
  StackProbe plain;

  c.prefault_stack = true;
  auto a = RtThread::start(c, [&] { prefaulted = probe_stack_below_frame(); });
  ASSERT_TRUE(a.ok()) << a.error().message;
  a->join();

  c.prefault_stack = false;
  auto b = RtThread::start(c, [&] { plain = probe_stack_below_frame(); });
  ASSERT_TRUE(b.ok()) << b.error().message;
  b->join();

  ASSERT_GE(prefaulted.pages, 16U);  // a meaningful span was probed
  EXPECT_EQ(prefaulted.missing, 0U);
  EXPECT_GT(plain.missing, plain.pages / 2);  // the control: untouched stack is not resident
}

TEST(RtThread, MovedThreadIsJoinedOnceByItsNewOwner) {
  std::atomic<int> runs{0};
  RtThread outer;
  {
    auto t = RtThread::start(ThreadConfig{}, [&] { runs.fetch_add(1); });
    ASSERT_TRUE(t.ok());
    outer = std::move(*t);
    EXPECT_FALSE(t->joinable());
  }
  EXPECT_TRUE(outer.joinable());
  outer.join();
  EXPECT_EQ(runs.load(), 1);
}

TEST(ApplyToCallingThread, SetsPolicyPriorityAffinityAndName) {
  ThreadConfig c = fifo(5);
  c.name = "lauv-applied";
  c.cpus = {0};
  Status status;
  int policy = -1;
  sched_param param{};
  cpu_set_t set;
  CPU_ZERO(&set);
  char name[32] = {};
  std::thread t([&] {
    status = apply_to_calling_thread(c);
    pthread_getschedparam(pthread_self(), &policy, &param);
    pthread_getaffinity_np(pthread_self(), sizeof set, &set);
    pthread_getname_np(pthread_self(), name, sizeof name);
  });
  t.join();
  if (!status.ok() && status.error().code == ErrorCode::kPermissionDenied) {
    GTEST_SKIP() << "not permitted here: " << status.error().message;
  }
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_EQ(policy, SCHED_FIFO);
  EXPECT_EQ(param.sched_priority, 5);
  EXPECT_EQ(CPU_COUNT(&set), 1);
  EXPECT_TRUE(CPU_ISSET(0, &set));
  EXPECT_STREQ(name, "lauv-applied");
}

TEST(ApplyToCallingThread, RefusedConfigurationLeavesTheThreadUnchanged) {
  ThreadConfig c = fifo(100);
  Status status;
  int policy = -1;
  std::thread t([&] {
    status = apply_to_calling_thread(c);
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
  });
  t.join();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(policy, SCHED_OTHER);
}

}  // namespace
}  // namespace lauv::platform
