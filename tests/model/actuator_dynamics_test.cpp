#include "lauv/model/actuator_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lauv::model {
namespace {

// Spec §3 numbers, written here independently of the vehicle file.
ThrusterParams spec_thruster() {
  ThrusterParams p;
  p.max_rpm = 2500;
  p.time_constant = 0.15;
  p.max_thrust = 14.4;
  p.K_prop = -0.06;
  return p;
}

FinParams spec_fins() {
  FinParams f;
  f.max_angle = 25.0 * M_PI / 180.0;
  f.max_rate = 333.0 * M_PI / 180.0;
  return f;
}

VehicleParams spec_vehicle() {
  VehicleParams v;
  v.thruster = spec_thruster();
  v.fins = spec_fins();
  return v;
}

TEST(Thruster, FirstOrderLagReaches63PercentAfterOneTimeConstant) {
  const ThrusterDynamics t(spec_thruster());
  double rpm = 0;
  const double dt = 0.001;
  for (int i = 0; i < 150; ++i)
    rpm = t.step(rpm, 1.0, dt);  // 0.15 s = T
  EXPECT_NEAR(rpm, 2500.0 * (1.0 - std::exp(-1.0)), 1e-9);
}

TEST(Thruster, DiscretisationIsExactForAnyStep) {
  const ThrusterDynamics t(spec_thruster());
  // One step of 0.3 s equals two of 0.15 s: the lag is integrated exactly.
  const double one = t.step(100.0, 0.5, 0.3);
  const double two = t.step(t.step(100.0, 0.5, 0.15), 0.5, 0.15);
  EXPECT_NEAR(one, two, 1e-9);
  EXPECT_NEAR(one, 1250.0 + (100.0 - 1250.0) * std::exp(-2.0), 1e-9);
}

TEST(Thruster, ThrustIsQuadraticInRpmAndSigned) {
  const ThrusterDynamics t(spec_thruster());
  EXPECT_DOUBLE_EQ(t.thrust(2500), 14.4);
  EXPECT_DOUBLE_EQ(t.thrust(-2500), -14.4);
  EXPECT_DOUBLE_EQ(t.thrust(1250), 14.4 / 4);
  EXPECT_DOUBLE_EQ(t.thrust(0), 0.0);
}

TEST(Thruster, CommandForThrustInvertsTheSteadyState) {
  const ThrusterDynamics t(spec_thruster());
  for (double x : {-14.4, -3.0, 0.0, 2.0, 8.5, 14.4}) {
    const double a = t.command_for_thrust(x);
    EXPECT_NEAR(t.thrust(a * 2500), x, 1e-12) << x;
  }
  EXPECT_DOUBLE_EQ(t.command_for_thrust(100.0), 1.0);  // saturates
}

TEST(FinServo, RateLimitedAt333DegreesPerSecond) {
  const FinServoDynamics s(spec_fins());
  const double deg = M_PI / 180.0;
  double a = 0;
  for (int i = 0; i < 5; ++i)
    a = s.step(a, 20 * deg, 0.01);  // 0.05 s
  EXPECT_NEAR(a, 333.0 * 0.05 * deg, 1e-12);
  for (int i = 0; i < 5; ++i)
    a = s.step(a, 20 * deg, 0.01);
  EXPECT_NEAR(a, 20 * deg, 1e-12);  // reached, no overshoot
}

TEST(FinServo, SaturatesAt25Degrees) {
  const FinServoDynamics s(spec_fins());
  double a = 0;
  for (int i = 0; i < 100; ++i)
    a = s.step(a, -1.0, 0.01);
  EXPECT_NEAR(a, -25.0 * M_PI / 180.0, 1e-12);
}

TEST(ActuatorDynamics, NonFiniteCommandsAreIgnoredAndOutOfRangeSaturated) {
  ActuatorDynamics act(spec_vehicle());
  ActuatorCommand c;
  c.thruster = 0.5;
  c.fin_angle = {0.1, 0.2, -0.1, -0.2};
  act.set_command(c);
  ActuatorCommand bad;
  bad.thruster = std::numeric_limits<double>::quiet_NaN();
  bad.fin_angle = {std::numeric_limits<double>::infinity(), 5.0, 0.0,
                   -std::numeric_limits<double>::infinity()};
  act.set_command(bad);
  EXPECT_EQ(act.command().thruster, 0.5);
  EXPECT_EQ(act.command().fin_angle[0], 0.1);
  EXPECT_NEAR(act.command().fin_angle[1], 25.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(act.command().fin_angle[2], 0.0);
  EXPECT_EQ(act.command().fin_angle[3], -0.2);
  ActuatorCommand big;
  big.thruster = -7;
  act.set_command(big);
  EXPECT_EQ(act.command().thruster, -1.0);
}

TEST(ActuatorDynamics, ActuationReportsThrustOfTheCurrentRpm) {
  ActuatorDynamics act(spec_vehicle());
  ActuatorCommand c;
  c.thruster = 1.0;
  act.set_command(c);
  for (int i = 0; i < 1000; ++i)
    act.step(0.01);  // 10 s ≫ 0.15 s
  EXPECT_NEAR(act.state().rpm, 2500.0, 1e-6);
  EXPECT_NEAR(act.actuation().propeller_thrust, 14.4, 1e-6);
}

// What fault injection leaves the actuators (ActuatorHealth): the model obeys it.
TEST(ActuatorHealth, AJammedFinGoesToItsAngleAtItsRateAndHoldsItWhateverIsCommanded) {
  ActuatorDynamics a(spec_vehicle());
  ActuatorHealth h;
  h.fins[1].jammed = true;
  h.fins[1].jam_angle = 0.1;
  a.set_health(h);
  ActuatorCommand c;
  c.fin_angle = {0.3, -0.3, 0.3, -0.3};
  a.set_command(c);
  a.step(0.01);  // 333 °/s × 10 ms = 0.058 rad
  EXPECT_NEAR(a.state().fin_angle[1], 333.0 * M_PI / 180.0 * 0.01, 1e-12);
  for (int i = 0; i < 100; ++i)
    a.step(0.01);
  EXPECT_EQ(a.state().fin_angle[1], 0.1);
  EXPECT_NEAR(a.state().fin_angle[0], 0.3, 1e-12) << "the other fins follow their command";
  a.set_health({});
  a.step(1.0);
  EXPECT_NEAR(a.state().fin_angle[1], -0.3, 1e-12) << "freed, it follows again";
}

TEST(ActuatorHealth, AReducedRangeAndASlowerServoLimitOnlyTheirFin) {
  ActuatorDynamics a(spec_vehicle());
  ActuatorHealth h;
  h.fins[3].max_angle = 0.05;
  h.fins[0].max_rate = 0.5;
  a.set_health(h);
  ActuatorCommand c;
  c.fin_angle = {0.3, 0.3, 0.3, 0.3};
  a.set_command(c);
  a.step(0.1);
  EXPECT_NEAR(a.state().fin_angle[0], 0.05, 1e-12);  // 0.5 rad/s × 0.1 s
  EXPECT_EQ(a.state().fin_angle[1], 0.3) << "a healthy fin reaches its command";
  EXPECT_EQ(a.state().fin_angle[3], 0.05);
}

TEST(ActuatorHealth, EfficiencyScalesThrustAStuckRotorHoldsAndADeadMotorSpinsDown) {
  ActuatorDynamics a(spec_vehicle());
  ActuatorState s;
  s.rpm = 2500;
  a.set_state(s);
  ActuatorCommand c;
  c.thruster = 1.0;
  a.set_command(c);
  ActuatorHealth h;
  h.thruster.efficiency = 0.25;
  a.set_health(h);
  EXPECT_DOUBLE_EQ(a.actuation().propeller_thrust, 0.25 * 14.4);
  h = {};
  h.thruster.stuck = true;
  h.thruster.stuck_rpm = 800;
  a.set_health(h);
  a.step(0.01);
  EXPECT_EQ(a.state().rpm, 800);
  h = {};
  h.thruster.dead = true;
  a.set_health(h);
  a.step(0.15);  // one time constant toward 0
  EXPECT_NEAR(a.state().rpm, 800 * std::exp(-1.0), 1e-9);
}

}  // namespace
}  // namespace lauv::model
