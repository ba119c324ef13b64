// A lock-free single-producer single-consumer queue of plain data, for handing
// samples and commands between the real-time loop and non-real-time threads
// (DDS I/O, logging) without a mutex the loop could block on.
//
// Exactly one thread calls try_push and exactly one thread calls try_pop. Both
// are wait-free, never allocate and never block: a full queue refuses the push
// and the producer decides what to drop; an empty one refuses the pop. The
// storage is allocated once, in the constructor.
//
// Memory ordering: the producer writes the slot, then publishes the new tail
// with a release store; the consumer reads the tail with acquire before reading
// the slot, and publishes the new head with release after it, which the
// producer reads with acquire before reusing the slot. Each side keeps a cached
// copy of the other's index so the shared cache line is touched only when the
// queue looks full (producer) or empty (consumer); the indices live on separate
// cache lines so the two threads do not false-share.
#pragma once

#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace lauv::platform {

/// What the queue can carry: copied with memcpy semantics, no destructor to run.
template <class T>
concept SpscElement = std::is_trivially_copyable_v<T> && std::is_default_constructible_v<T>;

template <SpscElement T>
class SpscQueue {
 public:
  /// Room for exactly `capacity` items. Throws std::invalid_argument if
  /// capacity is 0 or above 2^32.
  explicit SpscQueue(std::size_t capacity)
      : capacity_(capacity),
        mask_(checked_storage(capacity) - 1),
        slots_(std::make_unique<T[]>(mask_ + 1)) {}

  SpscQueue(const SpscQueue&) = delete;
  SpscQueue& operator=(const SpscQueue&) = delete;

  /// Producer only. False (and nothing stored) if the queue is full.
  bool try_push(const T& item) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - head_cache_ == capacity_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail - head_cache_ == capacity_)
        return false;
    }
    slots_[tail & mask_] = item;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  /// Consumer only. False (and `out` untouched) if the queue is empty.
  bool try_pop(T& out) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_cache_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head == tail_cache_)
        return false;
    }
    out = slots_[head & mask_];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer only.
  std::optional<T> try_pop() noexcept {
    T item;
    if (!try_pop(item))
      return std::nullopt;
    return item;
  }

  std::size_t capacity() const noexcept { return capacity_; }

  /// Items in the queue at some instant during the call; exact only when
  /// neither side is active. For statistics, not for control flow.
  std::size_t size_approx() const noexcept {
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    const std::uint64_t tail = tail_.load(std::memory_order_acquire);
    return tail >= head ? static_cast<std::size_t>(tail - head) : 0;
  }

 private:
  static constexpr std::size_t kCacheLine = 64;

  static std::size_t checked_storage(std::size_t capacity) {
    if (capacity == 0 || capacity > (std::size_t{1} << 32)) {
      throw std::invalid_argument("SpscQueue: capacity must be 1..2^32, got " +
                                  std::to_string(capacity));
    }
    return std::bit_ceil(capacity);  // a power of two, so a slot is index & mask
  }

  // Read-only after construction, shared by both sides.
  const std::uint64_t capacity_;
  const std::uint64_t mask_;
  const std::unique_ptr<T[]> slots_;

  // The producer's line: the index it publishes and its view of the consumer's.
  // Indices count items ever pushed/popped; 64 bits never wrap in practice.
  alignas(kCacheLine) std::atomic<std::uint64_t> tail_{0};
  std::uint64_t head_cache_ = 0;

  // The consumer's line.
  alignas(kCacheLine) std::atomic<std::uint64_t> head_{0};
  std::uint64_t tail_cache_ = 0;
  // The class is cache-line aligned, so its size is whole lines and whatever
  // follows it in memory cannot share the consumer's line.
};

}  // namespace lauv::platform
