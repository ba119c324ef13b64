#include "lauv/platform/spsc_queue.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

namespace lauv::platform {
namespace {

static_assert(SpscElement<int>);
static_assert(!SpscElement<std::string>);  // not trivially copyable: refused at compile time
static_assert(alignof(SpscQueue<int>) >= 64);

TEST(SpscQueue, HoldsExactlyItsCapacityThenRefuses) {
  SpscQueue<int> q(5);  // not a power of two: storage is 8, capacity stays 5
  EXPECT_EQ(q.capacity(), 5U);
  for (int i = 0; i < 5; ++i)
    EXPECT_TRUE(q.try_push(i)) << i;
  EXPECT_FALSE(q.try_push(99));
  EXPECT_EQ(q.size_approx(), 5U);
  for (int i = 0; i < 5; ++i) {
    int v = -1;
    ASSERT_TRUE(q.try_pop(v));
    EXPECT_EQ(v, i);
  }
  int untouched = 42;
  EXPECT_FALSE(q.try_pop(untouched));
  EXPECT_EQ(untouched, 42);
  EXPECT_FALSE(q.try_pop().has_value());
  EXPECT_EQ(q.size_approx(), 0U);
}

TEST(SpscQueue, StaysInOrderAcrossManyWrapArounds) {
  SpscQueue<std::uint32_t> q(3);
  std::uint32_t next_in = 0;
  std::uint32_t next_out = 0;
  for (int round = 0; round < 1000; ++round) {
    const int pushes = 1 + round % 3;  // 1..3, never more than the room
    for (int i = 0; i < pushes; ++i)
      ASSERT_TRUE(q.try_push(next_in++));
    if (round % 3 == 2) {
      ASSERT_FALSE(q.try_push(0xFFFFFFFF));  // full now
    }
    while (auto v = q.try_pop())
      ASSERT_EQ(*v, next_out++);
  }
  EXPECT_EQ(next_in, next_out);
}

TEST(SpscQueue, CapacityOneWorks) {
  SpscQueue<char> q(1);
  EXPECT_TRUE(q.try_push('a'));
  EXPECT_FALSE(q.try_push('b'));
  EXPECT_EQ(q.try_pop(), 'a');
  EXPECT_TRUE(q.try_push('c'));
  EXPECT_EQ(q.try_pop(), 'c');
}

TEST(SpscQueue, BadCapacityIsRefused) {
  EXPECT_THROW(SpscQueue<int>(0), std::invalid_argument);
  EXPECT_THROW(SpscQueue<int>((std::size_t{1} << 32) + 1), std::invalid_argument);
}

// One producer, one consumer, a million sequence numbers: each arrives exactly
// once and in order. The queue is small so it is full and empty often.
TEST(SpscQueueConcurrent, MillionSequenceNumbersArriveOnceAndInOrder) {
  constexpr std::uint64_t kItems = 1'000'000;
  SpscQueue<std::uint64_t> q(64);
  std::uint64_t received = 0;
  std::uint64_t out_of_order = 0;
  std::thread consumer([&] {
    std::uint64_t expected = 0;
    while (expected < kItems) {
      std::uint64_t v = 0;
      if (!q.try_pop(v)) {
        std::this_thread::yield();
        continue;
      }
      if (v != expected)
        ++out_of_order;
      expected = v + 1;
      ++received;
    }
  });
  for (std::uint64_t i = 0; i < kItems; ++i) {
    while (!q.try_push(i))
      std::this_thread::yield();
  }
  consumer.join();
  EXPECT_EQ(received, kItems);
  EXPECT_EQ(out_of_order, 0U);
  EXPECT_FALSE(q.try_pop().has_value());  // nothing extra
}

// A multi-word payload is never seen half-written.
struct Sample {
  std::uint64_t seq;
  double x;
  double y;
  std::uint64_t check;
};

TEST(SpscQueueConcurrent, MultiWordItemsAreNeverTorn) {
  constexpr std::uint64_t kItems = 200'000;
  SpscQueue<Sample> q(16);
  std::uint64_t bad = 0;
  std::thread consumer([&] {
    for (std::uint64_t expected = 0; expected < kItems;) {
      Sample s{};
      if (!q.try_pop(s)) {
        std::this_thread::yield();
        continue;
      }
      const bool ok = s.seq == expected && s.x == static_cast<double>(s.seq) * 0.5 &&
                      s.y == -static_cast<double>(s.seq) && s.check == ~s.seq;
      if (!ok)
        ++bad;
      expected = s.seq + 1;
    }
  });
  for (std::uint64_t i = 0; i < kItems; ++i) {
    const Sample s{i, static_cast<double>(i) * 0.5, -static_cast<double>(i), ~i};
    while (!q.try_push(s))
      std::this_thread::yield();
  }
  consumer.join();
  EXPECT_EQ(bad, 0U);
}

}  // namespace
}  // namespace lauv::platform
