// The lock-step mechanism: the loop runs one tick per permit and waits, not
// spinning, when it has none. A controller (in-process, or the DDS lock-step
// protocol of the drivers issue) grants permits from any thread. Built on
// C++20 atomic wait/notify (a futex), so granting never blocks.
#pragma once

#include <atomic>
#include <cstdint>

namespace lauv::daemon {

class LockstepGate {
 public:
  /// Allows `n` more ticks. Any thread.
  void grant(std::int64_t n = 1) noexcept;
  /// Wakes a waiting acquire() so it can see that `stop` was set.
  void wake() noexcept;
  /// Loop thread: takes one permit, waiting for it; false if `stop` became true first.
  bool acquire(const std::atomic<bool>& stop) noexcept;
  /// True while acquire() is waiting: the loop is idle by design, not stalled.
  bool waiting() const noexcept { return waiting_.load(std::memory_order_acquire); }
  std::int64_t granted() const noexcept { return granted_.load(std::memory_order_acquire); }

 private:
  std::atomic<std::int64_t> permits_{0};
  std::atomic<std::int64_t> granted_{0};
  std::atomic<std::uint32_t> signal_{0};
  std::atomic<bool> waiting_{false};
};

}  // namespace lauv::daemon
