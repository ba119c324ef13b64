#include "lauv/daemon/lockstep_gate.hpp"

namespace lauv::daemon {

void LockstepGate::grant(std::int64_t n) noexcept {
  if (n <= 0)
    return;
  granted_.fetch_add(n, std::memory_order_acq_rel);
  permits_.fetch_add(n, std::memory_order_acq_rel);
  signal_.fetch_add(1, std::memory_order_release);
  signal_.notify_all();
}

void LockstepGate::wake() noexcept {
  signal_.fetch_add(1, std::memory_order_release);
  signal_.notify_all();
}

bool LockstepGate::acquire(const std::atomic<bool>& stop) noexcept {
  for (;;) {
    const std::uint32_t seen = signal_.load(std::memory_order_acquire);
    std::int64_t p = permits_.load(std::memory_order_acquire);
    while (p > 0) {
      if (permits_.compare_exchange_weak(p, p - 1, std::memory_order_acq_rel)) {
        waiting_.store(false, std::memory_order_release);
        return true;
      }
    }
    if (stop.load(std::memory_order_acquire)) {
      waiting_.store(false, std::memory_order_release);
      return false;
    }
    waiting_.store(true, std::memory_order_release);
    signal_.wait(seen, std::memory_order_acquire);  // returns once grant() or wake() ran
  }
}

}  // namespace lauv::daemon
