#include "lauv/platform/memory_lock.hpp"

#include <linux/capability.h>
#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "privileges.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LAUV_PLATFORM_SANITIZED 1
#else
#define LAUV_PLATFORM_SANITIZED 0
#endif

namespace lauv::platform {
namespace {

// Size of the process's address space in bytes (first field of /proc/self/statm).
std::uint64_t mapped_bytes() {
  std::ifstream in("/proc/self/statm");
  std::uint64_t pages = 0;
  in >> pages;
  return pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

constexpr const char* kHowToAllowLocking =
    "To allow it, set LimitMEMLOCK=infinity in the systemd unit (or `ulimit -l unlimited`, or a "
    "memlock line in /etc/security/limits.conf), or grant CAP_IPC_LOCK (run as root, "
    "AmbientCapabilities=CAP_IPC_LOCK in the unit, or `setcap cap_ipc_lock+ep` on the binary); "
    "otherwise run without memory locking and accept page-fault latency.";

}  // namespace

Status lock_all_memory() {
  const rlim_t limit = detail::soft_rlimit(RLIMIT_MEMLOCK);
  const bool cap_ipc_lock = detail::has_effective_capability(CAP_IPC_LOCK);
  if (LAUV_PLATFORM_SANITIZED &&
      (cap_ipc_lock || limit == RLIM_INFINITY || limit >= mapped_bytes())) {
    // The kernel would accept, and then populate terabytes of shadow memory.
    return Error{ErrorCode::kSystemError, 0,
                 "memory locking is disabled in sanitizer builds: mlockall would lock the "
                 "sanitizer's shadow memory; use a release build to lock memory"};
  }
  // The raw syscall: sanitizers intercept mlockall() and make it a silent no-op,
  // and a refusal must be the kernel's own in every build.
  if (syscall(SYS_mlockall, MCL_CURRENT | MCL_FUTURE) == 0)
    return {};
  const int err = errno;
  std::ostringstream msg;
  msg << "cannot lock memory with mlockall(MCL_CURRENT|MCL_FUTURE): " << detail::errno_text(err);
  switch (err) {
    case EPERM:
      msg << " (EPERM). RLIMIT_MEMLOCK is " << detail::rlimit_to_string(limit)
          << " bytes and the process " << (cap_ipc_lock ? "has" : "lacks") << " CAP_IPC_LOCK. "
          << kHowToAllowLocking
          << detail::hard_limit_note(RLIMIT_MEMLOCK, "LimitMEMLOCK=", "MEMLOCK");
      return Error{ErrorCode::kPermissionDenied, err, msg.str()};
    case ENOMEM:
      msg << " (ENOMEM). ";
      if (!cap_ipc_lock) {
        msg << "The process maps " << mapped_bytes() << " bytes but RLIMIT_MEMLOCK is "
            << detail::rlimit_to_string(limit) << " bytes and it lacks CAP_IPC_LOCK. "
            << kHowToAllowLocking
            << detail::hard_limit_note(RLIMIT_MEMLOCK, "LimitMEMLOCK=", "MEMLOCK");
        return Error{ErrorCode::kResourceLimit, err, msg.str()};
      }
      msg << "There is not enough free RAM to lock the " << mapped_bytes()
          << " bytes the process maps; reduce its footprint or free memory.";
      return Error{ErrorCode::kResourceLimit, err, msg.str()};
    case EAGAIN:
      msg << " (EAGAIN): some of the memory could not be locked (free RAM or the system's "
             "locked-memory limits); reduce the footprint or free memory.";
      return Error{ErrorCode::kResourceLimit, err, msg.str()};
    default:
      return Error{ErrorCode::kSystemError, err, msg.str()};
  }
}

Status unlock_all_memory() {
  if (syscall(SYS_munlockall) == 0)
    return {};
  const int err = errno;
  return Error{ErrorCode::kSystemError, err, "munlockall: " + detail::errno_text(err)};
}

Status reserve_heap(std::size_t bytes) {
  // glibc returns 1 on success; another allocator (or a sanitizer) may not honour it.
  // M_ARENA_MAX 1: every thread allocates from the main arena, the one made
  // resident here; otherwise glibc gives each new thread (the loop) an arena of
  // its own whose first pages fault.
  if (mallopt(M_TRIM_THRESHOLD, -1) != 1 || mallopt(M_MMAP_MAX, 0) != 1 ||
      mallopt(M_ARENA_MAX, 1) != 1) {
    return Error{ErrorCode::kSystemError, 0,
                 "cannot keep a heap reserve: mallopt(M_TRIM_THRESHOLD / M_MMAP_MAX / "
                 "M_ARENA_MAX) was refused, "
                 "so the allocator in use is not glibc's malloc (a sanitizer or a replacement "
                 "allocator?)"};
  }
  if (bytes == 0)
    return {};
  auto* block = static_cast<volatile unsigned char*>(std::malloc(bytes));
  if (block == nullptr) {
    return Error{ErrorCode::kResourceLimit, ENOMEM,
                 "cannot reserve " + std::to_string(bytes) +
                     " bytes of heap: malloc failed (RLIMIT_AS, RLIMIT_DATA, RLIMIT_MEMLOCK under "
                     "mlockall, or free RAM)"};
  }
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  for (std::size_t i = 0; i < bytes; i += page)
    block[i] = 1;
  block[bytes - 1] = 1;
  // With trimming off the pages stay in the arena for later allocations.
  std::free(const_cast<unsigned char*>(block));
  return {};
}

ThreadRusage read_thread_rusage() noexcept {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);  // cannot fail for RUSAGE_THREAD with a valid pointer
  ThreadRusage r;
  r.minor_faults = u.ru_minflt;
  r.major_faults = u.ru_majflt;
  r.voluntary_switches = u.ru_nvcsw;
  r.involuntary_switches = u.ru_nivcsw;
  return r;
}

ThreadRusage operator-(const ThreadRusage& later, const ThreadRusage& earlier) noexcept {
  ThreadRusage d;
  d.minor_faults = later.minor_faults - earlier.minor_faults;
  d.major_faults = later.major_faults - earlier.major_faults;
  d.voluntary_switches = later.voluntary_switches - earlier.voluntary_switches;
  d.involuntary_switches = later.involuntary_switches - earlier.involuntary_switches;
  return d;
}

}  // namespace lauv::platform
