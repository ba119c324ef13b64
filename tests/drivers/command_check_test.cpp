// A command from the network is applied only if every value is finite, in
// range and addressed to this vehicle; the reason for a rejection is named.
#include "lauv/drivers/command_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace lauv::drivers {
namespace {

constexpr CommandLimits kLimits{1.0, 0.4363};

lauv_msg_ThrusterCommand thruster(double value, const char* vehicle = "lauv_1") {
  lauv_msg_ThrusterCommand c{};
  std::strcpy(c.header.vehicle, vehicle);
  c.header.sim_time_ns = 20'000'000;
  c.command = value;
  return c;
}

lauv_msg_FinCommand fins(double a0, double a1, double a2, double a3) {
  lauv_msg_FinCommand c{};
  std::strcpy(c.header.vehicle, "lauv_1");
  c.angle[0] = a0;
  c.angle[1] = a1;
  c.angle[2] = a2;
  c.angle[3] = a3;
  return c;
}

TEST(CommandCheck, AcceptsAValidThrusterCommandAsAnEvent) {
  const CheckedCommand r = check_command(thruster(-0.75), "lauv_1", 2, kLimits);
  ASSERT_EQ(r.rejection, Rejection::kNone);
  EXPECT_EQ(r.event.vehicle, 2);
  EXPECT_EQ(r.event.sim_time_ns, 20'000'000);
  EXPECT_TRUE(r.event.has_thruster);
  EXPECT_FALSE(r.event.has_fins);
  EXPECT_DOUBLE_EQ(r.event.thruster, -0.75);
}

TEST(CommandCheck, LimitsAreInclusive) {
  EXPECT_EQ(check_command(thruster(1.0), "lauv_1", 0, kLimits).rejection, Rejection::kNone);
  EXPECT_EQ(check_command(fins(0.4363, -0.4363, 0, 0), "lauv_1", 0, kLimits).rejection,
            Rejection::kNone);
}

TEST(CommandCheck, RejectsNonFiniteThrust) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(check_command(thruster(bad), "lauv_1", 0, kLimits).rejection, Rejection::kNonFinite);
  }
}

TEST(CommandCheck, RejectsOutOfRangeThrustRatherThanClamping) {
  EXPECT_EQ(check_command(thruster(1.0001), "lauv_1", 0, kLimits).rejection,
            Rejection::kOutOfRange);
  EXPECT_EQ(check_command(thruster(-3), "lauv_1", 0, kLimits).rejection, Rejection::kOutOfRange);
}

TEST(CommandCheck, RejectsACommandForAnotherVehicle) {
  EXPECT_EQ(check_command(thruster(0.1, "lauv_2"), "lauv_1", 0, kLimits).rejection,
            Rejection::kWrongVehicle);
}

TEST(CommandCheck, RejectsNegativeSimTime) {
  lauv_msg_ThrusterCommand c = thruster(0.1);
  c.header.sim_time_ns = -1;
  EXPECT_EQ(check_command(c, "lauv_1", 0, kLimits).rejection, Rejection::kOutOfRange);
}

TEST(CommandCheck, OneBadFinRejectsTheWholeFinCommand) {
  EXPECT_EQ(check_command(fins(0, 0, 0.5, 0), "lauv_1", 0, kLimits).rejection,
            Rejection::kOutOfRange);
  // A NaN is reported as such even when another fin is also out of range.
  EXPECT_EQ(check_command(fins(0.9, 0, 0, std::nan("")), "lauv_1", 0, kLimits).rejection,
            Rejection::kNonFinite);
  const CheckedCommand ok = check_command(fins(0.1, -0.2, 0.3, -0.4), "lauv_1", 1, kLimits);
  ASSERT_EQ(ok.rejection, Rejection::kNone);
  EXPECT_TRUE(ok.event.has_fins);
  EXPECT_FALSE(ok.event.has_thruster);
  EXPECT_DOUBLE_EQ(ok.event.fins[3], -0.4);
}

}  // namespace
}  // namespace lauv::drivers
