#include "lauv/platform/memory_lock.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "unprivileged_child.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LAUV_SANITIZED 1
#else
#define LAUV_SANITIZED 0
#endif

namespace lauv::platform {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::size_t kPage = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));

// VmLck of this process in kB, read from /proc (independent of mlockall's result).
long locked_kib() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmLck:", 0) == 0)
      return std::stol(line.substr(6));
  }
  return -1;
}

// Fresh anonymous memory in small pages, so each first touch is one minor fault.
struct FreshPages {
  explicit FreshPages(std::size_t n) : size(n * kPage) {
    addr = static_cast<unsigned char*>(
        mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
    madvise(addr, size, MADV_NOHUGEPAGE);
  }
  ~FreshPages() { munmap(addr, size); }
  void touch() {
    for (std::size_t i = 0; i < size; i += kPage)
      static_cast<volatile unsigned char*>(addr)[i] = 1;
  }
  std::size_t size;
  unsigned char* addr;
};

TEST(LockAllMemory, RefusedWithoutRlimitOrCapabilitySayingWhatToDo) {
  const auto child = test_support::run_unprivileged({{RLIMIT_MEMLOCK, 0}}, [] {
    const Status s = lock_all_memory();
    if (s.ok())
      return std::string("UNEXPECTED: locked");
    return std::to_string(static_cast<int>(s.error().code)) + "|" + s.error().message;
  });
  ASSERT_TRUE(child.exited_normally) << child.output;
  ASSERT_THAT(child.output, Not(HasSubstr("SETUP:")));
  ASSERT_THAT(child.output, Not(HasSubstr("UNEXPECTED")));
  EXPECT_EQ(
      child.output.rfind(std::to_string(static_cast<int>(ErrorCode::kPermissionDenied)) + "|", 0),
      0U)
      << child.output;
  EXPECT_THAT(child.output, HasSubstr("cannot lock memory with mlockall(MCL_CURRENT|MCL_FUTURE)"));
  EXPECT_THAT(child.output, HasSubstr("EPERM"));
  EXPECT_THAT(child.output, HasSubstr("RLIMIT_MEMLOCK is 0 bytes"));
  EXPECT_THAT(child.output, HasSubstr("lacks CAP_IPC_LOCK"));
  EXPECT_THAT(child.output, HasSubstr("LimitMEMLOCK=infinity"));
  EXPECT_THAT(child.output, HasSubstr("setcap cap_ipc_lock+ep"));
}

TEST(LockAllMemory, LimitTooSmallForTheProcessIsReportedWithBothSizes) {
  const auto child = test_support::run_unprivileged({{RLIMIT_MEMLOCK, 65536}}, [] {
    const Status s = lock_all_memory();
    if (s.ok())
      return std::string("UNEXPECTED: locked");
    return std::to_string(static_cast<int>(s.error().code)) + "|" + s.error().message;
  });
  ASSERT_TRUE(child.exited_normally) << child.output;
  ASSERT_THAT(child.output, Not(HasSubstr("SETUP:")));
  EXPECT_EQ(
      child.output.rfind(std::to_string(static_cast<int>(ErrorCode::kResourceLimit)) + "|", 0), 0U)
      << child.output;
  EXPECT_THAT(child.output, HasSubstr("ENOMEM"));
  EXPECT_THAT(child.output, HasSubstr("RLIMIT_MEMLOCK is 65536 bytes"));
  EXPECT_THAT(child.output, HasSubstr("The process maps "));
  EXPECT_THAT(child.output, HasSubstr("LimitMEMLOCK=infinity"));
}

// A hard limit as low as the soft one is what a unit's LimitMEMLOCK= cannot
// lift when the service manager lacks CAP_SYS_RESOURCE (a container's PID 1):
// the message says so instead of only advising the unit setting.
TEST(LockAllMemory, AHardLimitAsLowAsTheSoftOneIsNamedAsWhatCapsTheUnitSetting) {
  const auto child = test_support::run_unprivileged({{RLIMIT_MEMLOCK, 65536}}, [] {
    rlimit lim{};
    getrlimit(RLIMIT_MEMLOCK, &lim);
    if (lim.rlim_max != 65536)
      return std::string("SETUP: hard limit ") + std::to_string(lim.rlim_max);
    const Status s = lock_all_memory();
    return s.ok() ? std::string("UNEXPECTED: locked") : s.error().message;
  });
  ASSERT_TRUE(child.exited_normally) << child.output;
  ASSERT_THAT(child.output, Not(HasSubstr("SETUP:")));
  EXPECT_THAT(child.output, HasSubstr("The hard limit is 65536 as well"));
  EXPECT_THAT(child.output, HasSubstr("capped by the service manager's own hard limit"));
  EXPECT_THAT(child.output, HasSubstr("systemd-nspawn --rlimit=MEMLOCK="));
}

TEST(LockAllMemory, LocksCurrentAndFutureMemoryWhenPermitted) {
  if (LAUV_SANITIZED) {
    GTEST_SKIP() << "sanitizer shadow memory is terabytes of reserved address space; "
                    "locking it is not meaningful";
  }
  const auto child = test_support::run_in_child([] {
    const Status s = lock_all_memory();
    if (!s.ok())
      return "REFUSED|" + s.error().message;
    const long before = locked_kib();
    FreshPages future(1024);  // 4 MiB mapped after the lock: locked too (MCL_FUTURE)
    const long after = locked_kib();
    return "OK|" + std::to_string(before) + "|" + std::to_string(after);
  });
  ASSERT_TRUE(child.exited_normally) << child.output;
  if (child.output.rfind("REFUSED|", 0) == 0)
    GTEST_SKIP() << "not permitted: " << child.output;
  long before = 0;
  long after = 0;
  ASSERT_EQ(std::sscanf(child.output.c_str(), "OK|%ld|%ld", &before, &after), 2) << child.output;
  EXPECT_GT(before, 0);
  EXPECT_GE(after - before, 4096);  // the whole 4 MiB mapping, in kB
}

TEST(ReserveHeap, LaterAllocationsReuseResidentPages) {
  if (LAUV_SANITIZED)
    GTEST_SKIP() << "sanitizers replace glibc's malloc";
  constexpr std::size_t kReserve = 64 << 20;
  constexpr std::size_t kUse = 32 << 20;
  auto faults_of_fresh_allocation = [](bool reserve) {
    return test_support::run_in_child([reserve] {
      if (reserve) {
        const Status s = reserve_heap(kReserve);
        if (!s.ok())
          return "REFUSED|" + s.error().message;
      }
      const ThreadRusage before = read_thread_rusage();
      auto* p = static_cast<volatile unsigned char*>(std::malloc(kUse));
      for (std::size_t i = 0; i < kUse; i += kPage)
        p[i] = 1;
      const ThreadRusage used = read_thread_rusage() - before;
      std::free(const_cast<unsigned char*>(p));
      return std::to_string(used.minor_faults + used.major_faults);
    });
  };
  const auto with = faults_of_fresh_allocation(true);
  const auto without = faults_of_fresh_allocation(false);
  ASSERT_TRUE(with.exited_normally && without.exited_normally);
  ASSERT_THAT(with.output, Not(HasSubstr("REFUSED"))) << with.output;
  const long pages = static_cast<long>(kUse / kPage);
  EXPECT_LT(std::stol(with.output), pages / 16) << "faults with the reserve";
  EXPECT_GE(std::stol(without.output), pages / 2) << "faults without (the control)";
}

TEST(ThreadRusage, MinorFaultsCountTouchingNewMemoryInThisThread) {
  constexpr std::size_t kPages = 2048;
  FreshPages mem(kPages);
  const ThreadRusage before = read_thread_rusage();
  mem.touch();
  const ThreadRusage d = read_thread_rusage() - before;
  EXPECT_GE(d.minor_faults, static_cast<std::int64_t>(kPages));
  EXPECT_EQ(d.major_faults, 0);
}

TEST(ThreadRusage, CountsOnlyTheCallingThread) {
  constexpr std::size_t kPages = 2048;
  FreshPages mem(kPages);
  ThreadRusage in_toucher;
  const ThreadRusage here_before = read_thread_rusage();
  std::thread toucher([&] {
    const ThreadRusage b = read_thread_rusage();
    mem.touch();
    in_toucher = read_thread_rusage() - b;
  });
  toucher.join();
  const ThreadRusage here = read_thread_rusage() - here_before;
  EXPECT_GE(in_toucher.minor_faults, static_cast<std::int64_t>(kPages));
  EXPECT_LT(here.minor_faults, static_cast<std::int64_t>(kPages / 4));
}

TEST(ThreadRusage, SleepingIsAVoluntaryContextSwitch) {
  const ThreadRusage before = read_thread_rusage();
  usleep(1000);
  const ThreadRusage d = read_thread_rusage() - before;
  EXPECT_GE(d.voluntary_switches, 1);
}

}  // namespace
}  // namespace lauv::platform
