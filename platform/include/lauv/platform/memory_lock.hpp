// Keeping the process resident, and checking that it is. A page fault in the
// loop thread costs microseconds to milliseconds, so at start-up the daemon
// locks all current and future memory (mlockall), prefaults a heap reserve that
// later start-up allocations are served from, and afterwards counts the faults
// and context switches of the loop thread to prove it stays clean.
//
// Where the system refuses the lock (RLIMIT_MEMLOCK too small, no CAP_IPC_LOCK)
// the error names the limit and the fixes (LimitMEMLOCK=infinity in the unit,
// CAP_IPC_LOCK), so the daemon can run degraded or refuse to start.
#pragma once

#include <cstddef>
#include <cstdint>

#include "lauv/platform/result.hpp"

namespace lauv::platform {

/// mlockall(MCL_CURRENT | MCL_FUTURE). Afterwards every new mapping (thread
/// stacks, heap growth) is locked and populated when it is made, and fails
/// with ENOMEM/EAGAIN if RLIMIT_MEMLOCK would be exceeded. In sanitizer
/// builds only the kernel's refusals are real: a lock that would succeed is
/// refused instead, since it would lock the sanitizer's shadow memory.
Status lock_all_memory();

/// munlockall(), for orderly shutdown and tests.
Status unlock_all_memory();

/// Makes `bytes` of heap resident and keeps them in the process: stops glibc
/// from returning freed memory to the kernel (M_TRIM_THRESHOLD) and from
/// serving large blocks by mmap (M_MMAP_MAX 0) and from giving threads arenas
/// of their own (M_ARENA_MAX 1), then mallocs, touches every page and frees.
/// Later allocations of every thread reuse those pages without faulting; call
/// it from the main thread before the other threads start. Fails if the allocator is not glibc's or
/// the memory is not available.
Status reserve_heap(std::size_t bytes);

/// Page faults and context switches of the calling thread since it started
/// (getrusage RUSAGE_THREAD).
struct ThreadRusage {
  std::int64_t minor_faults = 0;          ///< served without I/O (first touch, copy-on-write)
  std::int64_t major_faults = 0;          ///< needed I/O (paged out, file not cached)
  std::int64_t voluntary_switches = 0;    ///< the thread blocked (sleep, I/O, lock)
  std::int64_t involuntary_switches = 0;  ///< the thread was preempted
};

/// The counters of the calling thread; cheap (one syscall), allowed in the loop.
ThreadRusage read_thread_rusage() noexcept;

/// Counter differences, e.g. over one tick or one run.
ThreadRusage operator-(const ThreadRusage& later, const ThreadRusage& earlier) noexcept;

}  // namespace lauv::platform
