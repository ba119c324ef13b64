// Real-time threads: a thread created with an explicit scheduling policy,
// priority, CPU affinity, name and stack size, its stack prefaulted so the
// loop never takes a page fault on it. The scheduling is set through pthread
// attributes with PTHREAD_EXPLICIT_SCHED, so the thread never starts with its
// creator's policy by accident.
//
// When the kernel refuses (no CAP_SYS_NICE and RLIMIT_RTPRIO too low, a
// priority out of range, a CPU outside the allowed set) the call returns an
// Error naming what was refused and what the operator can change
// (LimitRTPRIO= in the systemd unit, setcap cap_sys_nice, ...), so the daemon
// can run degraded or refuse to start, as configured.
#pragma once

#include <pthread.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "lauv/platform/result.hpp"

namespace lauv::platform {

enum class SchedPolicy {
  kOther,       ///< SCHED_OTHER, the time-sharing default; priority must be 0
  kFifo,        ///< SCHED_FIFO, fixed priority, runs until it blocks
  kRoundRobin,  ///< SCHED_RR, SCHED_FIFO with a time slice among equals
};

/// "SCHED_OTHER", "SCHED_FIFO" or "SCHED_RR".
const char* to_string(SchedPolicy policy) noexcept;

/// Stack bytes left untouched at the low end by prefaulting: room for the
/// prefaulting frames themselves, so prefaulting can never overflow the stack.
inline constexpr std::size_t kStackPrefaultMargin = 64 * 1024;

struct ThreadConfig {
  /// Shown by ps/top; at most 15 bytes (the kernel's limit). Empty: not set.
  std::string name;
  SchedPolicy policy = SchedPolicy::kOther;
  /// 0 for SCHED_OTHER; sched_get_priority_min..max (1..99 on Linux) otherwise.
  int priority = 0;
  /// CPUs the thread may run on; empty keeps the creator's set.
  std::vector<int> cpus;
  /// Stack size in bytes, at least PTHREAD_STACK_MIN + kStackPrefaultMargin.
  /// Kept small: with mlockall every byte of every stack is resident.
  std::size_t stack_size = 512 * 1024;
  /// Before running the body, touch the stack from the thread's first frame
  /// down to kStackPrefaultMargin above its low end (what glibc keeps at the top
  /// for TLS is measured, not guessed).
  bool prefault_stack = true;
};

/// Checks a configuration without creating anything: priority range for the
/// policy, name length, CPUs in this process's allowed set, stack size.
Status check_thread_config(const ThreadConfig& config);

/// A joinable thread. Destroying a joinable RtThread joins it (like std::jthread,
/// without a stop token: the body must return by itself).
class RtThread {
 public:
  /// Creates the thread as configured and runs `body` on it. An exception that
  /// escapes `body` terminates the process, as with std::thread.
  static Result<RtThread> start(const ThreadConfig& config, std::function<void()> body);

  RtThread() noexcept = default;
  RtThread(RtThread&& other) noexcept;
  RtThread& operator=(RtThread&& other) noexcept;
  RtThread(const RtThread&) = delete;
  RtThread& operator=(const RtThread&) = delete;
  ~RtThread();

  bool joinable() const noexcept { return joinable_; }
  void join() noexcept;
  pthread_t native_handle() const noexcept { return handle_; }

 private:
  pthread_t handle_{};
  bool joinable_ = false;
};

/// Applies policy, priority, affinity and name of `config` to the calling
/// thread (e.g. the main thread that becomes the loop) and, if
/// config.prefault_stack, prefaults up to config.stack_size bytes of its stack
/// below the current frame (never more than the stack has free). On error the
/// scheduling is unchanged.
Status apply_to_calling_thread(const ThreadConfig& config);

/// Touches `bytes` of the calling thread's stack below the current frame so
/// those pages are resident. The caller must leave room (kStackPrefaultMargin).
void prefault_stack(std::size_t bytes) noexcept;

}  // namespace lauv::platform
