// The daemon's side of the lock-step protocol, without DDS: a tick is granted
// only when every registered controller acknowledged it and the commands its
// acknowledgement names have arrived, whichever comes first; the first tick
// waits for registrations and a settle time; late controllers are named.
#include "lauv/daemon/lockstep_coordinator.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace lauv::daemon {
namespace {

using namespace std::chrono_literals;
using platform::MonotonicTime;

MonotonicTime at(std::chrono::milliseconds t) {
  return MonotonicTime{t};
}

lauv_msg_LockstepAck ack(const char* controller, std::int64_t tick, std::uint64_t thruster_seq = 0,
                         std::uint64_t fin_seq = 0, const char* vehicle = "lauv_1") {
  lauv_msg_LockstepAck a{};
  std::strcpy(a.header.vehicle, vehicle);
  std::strcpy(a.controller, controller);
  a.tick = tick;
  a.thruster_seq = thruster_seq;
  a.fin_seq = fin_seq;
  return a;
}

class Lockstep : public ::testing::Test {
 protected:
  // Two controllers, 1 s per tick, 10 s for tick 0, 200 ms settle.
  LockstepCoordinator c{{"autopilot", "logger"}, 1s, 10s, 200ms};
  void register_both(MonotonicTime t) {
    EXPECT_EQ(c.on_ack(ack("autopilot", -1), t), AckResult::kRegistered);
    EXPECT_EQ(c.on_ack(ack("logger", -1, 0, 0, "lauv_2"), t), AckResult::kRegistered);
  }
};

TEST_F(Lockstep, FirstTickWaitsForEveryRegistrationAndTheSettleTime) {
  c.start(at(0ms));
  EXPECT_EQ(c.on_ack(ack("autopilot", -1), at(10ms)), AckResult::kRegistered);
  EXPECT_EQ(c.on_ack(ack("autopilot", 0), at(20ms)), AckResult::kAccepted);
  EXPECT_FALSE(c.try_advance(at(500ms))) << "logger has not registered";
  EXPECT_EQ(c.on_ack(ack("logger", -1, 0, 0, "lauv_2"), at(600ms)), AckResult::kRegistered);
  EXPECT_EQ(c.on_ack(ack("logger", 0, 0, 0, "lauv_2"), at(600ms)), AckResult::kAccepted);
  EXPECT_FALSE(c.try_advance(at(700ms))) << "within 200 ms of the last registration";
  EXPECT_TRUE(c.try_advance(at(800ms)));
  EXPECT_EQ(c.awaited(), 1);
}

TEST_F(Lockstep, ATickNeedsEveryControllersAcknowledgement) {
  c.start(at(0ms));
  register_both(at(0ms));
  c.on_ack(ack("autopilot", 0), at(0ms));
  c.on_ack(ack("logger", 0, 0, 0, "lauv_2"), at(0ms));
  ASSERT_TRUE(c.try_advance(at(300ms)));
  EXPECT_EQ(c.on_ack(ack("autopilot", 1), at(310ms)), AckResult::kAccepted);
  EXPECT_FALSE(c.try_advance(at(320ms)));
  EXPECT_EQ(c.on_ack(ack("logger", 1, 0, 0, "lauv_2"), at(330ms)), AckResult::kAccepted);
  EXPECT_TRUE(c.try_advance(at(340ms)));
  EXPECT_FALSE(c.try_advance(at(350ms))) << "one grant per tick";
}

TEST_F(Lockstep, AnAcknowledgementWaitsForTheCommandsItNames) {
  c.start(at(0ms));
  register_both(at(0ms));
  c.on_ack(ack("logger", 0, 0, 0, "lauv_2"), at(0ms));
  // The autopilot wrote thruster command 3 and fin command 5 for tick 0 but
  // its acknowledgement overtook them.
  c.on_ack(ack("autopilot", 0, 3, 5), at(0ms));
  c.on_command("lauv_1", true, 3);
  EXPECT_FALSE(c.try_advance(at(300ms)));
  EXPECT_EQ(c.missing(), std::vector<std::string>{"autopilot (commands not arrived)"});
  c.on_command("lauv_2", false, 5);  // another vehicle's commands do not count
  EXPECT_FALSE(c.try_advance(at(300ms)));
  c.on_command("lauv_1", false, 5);
  EXPECT_TRUE(c.try_advance(at(300ms)));
}

TEST_F(Lockstep, DuplicatesUnknownControllersAndFutureTicksAreNotCounted) {
  c.start(at(0ms));
  register_both(at(0ms));
  EXPECT_EQ(c.on_ack(ack("autopilot", -1), at(0ms)), AckResult::kDuplicate);
  EXPECT_EQ(c.on_ack(ack("stranger", 0), at(0ms)), AckResult::kUnknownController);
  EXPECT_EQ(c.on_ack(ack("autopilot", 1), at(0ms)), AckResult::kFromTheFuture);
  EXPECT_FALSE(c.try_advance(at(300ms)));
  c.on_ack(ack("autopilot", 0), at(0ms));
  EXPECT_EQ(c.on_ack(ack("autopilot", 0), at(0ms)), AckResult::kDuplicate);
  c.on_ack(ack("logger", 0, 0, 0, "lauv_2"), at(0ms));
  ASSERT_TRUE(c.try_advance(at(300ms)));
  EXPECT_EQ(c.on_ack(ack("autopilot", 0), at(400ms)), AckResult::kDuplicate) << "a late repeat";
}

TEST_F(Lockstep, LateControllersAreNamedOnlyAfterTheTimeout) {
  c.start(at(0ms));
  EXPECT_TRUE(c.overdue(at(9s)).empty()) << "tick 0 has 10 s";
  EXPECT_EQ(c.overdue(at(11s)),
            (std::vector<std::string>{"autopilot (not registered)", "logger (not registered)"}));
  register_both(at(11s));
  c.on_ack(ack("autopilot", 0), at(11s));
  c.on_ack(ack("logger", 0, 0, 0, "lauv_2"), at(11s));
  ASSERT_TRUE(c.try_advance(at(12s)));
  c.on_ack(ack("logger", 1, 0, 0, "lauv_2"), at(12s));
  EXPECT_TRUE(c.overdue(at(12s) + 900ms).empty()) << "later ticks have 1 s";
  EXPECT_EQ(c.overdue(at(12s) + 1100ms), std::vector<std::string>{"autopilot"});
}

TEST_F(Lockstep, ALeftControllerIsNoLongerWaitedForAndTheRunEndsWhenAllLeave) {
  c.start(at(0ms));
  register_both(at(0ms));
  c.on_ack(ack("autopilot", 0), at(0ms));
  c.on_ack(ack("logger", 0, 0, 0, "lauv_2"), at(0ms));
  ASSERT_TRUE(c.try_advance(at(300ms)));
  EXPECT_EQ(c.on_ack(ack("logger", -2, 0, 0, "lauv_2"), at(310ms)), AckResult::kLeft);
  EXPECT_FALSE(c.all_left());
  c.on_ack(ack("autopilot", 1), at(320ms));
  EXPECT_TRUE(c.try_advance(at(330ms))) << "only the autopilot is waited for now";
  EXPECT_EQ(c.on_ack(ack("autopilot", -2), at(340ms)), AckResult::kLeft);
  EXPECT_TRUE(c.all_left());
  EXPECT_FALSE(c.try_advance(at(350ms)));
  EXPECT_TRUE(c.missing().empty());
}

}  // namespace
}  // namespace lauv::daemon
