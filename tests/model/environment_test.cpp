#include "lauv/model/environment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace lauv::model {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(OceanCurrent, ConstantWithoutVariation) {
  CurrentParams p;
  p.mean_ned = {0.2, -0.1, 0.0};
  OceanCurrent c(p, 1);
  for (int i = 0; i < 100; ++i)
    c.step(0.01);
  EXPECT_EQ(c.velocity_ned(), Vector3(0.2, -0.1, 0.0));
}

TEST(OceanCurrent, GaussMarkovHasTheConfiguredStationaryDeviation) {
  CurrentParams p;
  p.mean_ned = {0.3, 0.0, 0.0};
  p.sigma = 0.05;
  p.time_constant = 1.0;
  OceanCurrent c(p, 11);
  const double dt = 0.1;
  for (int i = 0; i < 100; ++i)
    c.step(dt);          // forget the zero start (10 T)
  const int n = 200000;  // 20000 T: many independent stretches
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    c.step(dt);
    const double x = c.velocity_ned().x() - 0.3;
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 0.05, 0.05 * 0.05);
  EXPECT_NEAR(mean, 0.0, 0.005);
}

TEST(OceanCurrent, SameSeedSameCurrent) {
  CurrentParams p;
  p.sigma = 0.1;
  OceanCurrent a(p, 3), b(p, 3), c(p, 4);
  for (int i = 0; i < 50; ++i) {
    a.step(0.01);
    b.step(0.01);
    c.step(0.01);
  }
  EXPECT_EQ(a.velocity_ned(), b.velocity_ned());
  EXPECT_NE(a.velocity_ned(), c.velocity_ned());
}

TEST(Environment, SurfaceSeabedAndAltitude) {
  EnvironmentParams p;
  EXPECT_FALSE(Environment(p, 0).has_seabed());
  p.seabed_depth = 30.0;
  Environment e(p, 0);
  EXPECT_TRUE(e.has_seabed());
  EXPECT_EQ(Environment::surface_depth(), 0.0);
  EXPECT_DOUBLE_EQ(e.altitude(Vector3(40.0, -7.0, 12.5)), 17.5);  // flat: the same everywhere
}

TEST(Environment, ASlopingSeabedDeepensAlongItsGradient) {
  EnvironmentParams p;
  p.seabed_depth = 20.0;
  p.seabed_slope = {0.1, -0.05};  // 1 m deeper per 10 m north, 0.5 m shallower per 10 m east
  const Environment e(p, 0);
  EXPECT_DOUBLE_EQ(e.seabed_depth_at(Vector3(0, 0, 0)), 20.0);
  EXPECT_DOUBLE_EQ(e.seabed_depth_at(Vector3(50.0, 20.0, 3.0)), 20.0 + 5.0 - 1.0);
  EXPECT_DOUBLE_EQ(e.altitude(Vector3(50.0, 20.0, 4.0)), 20.0);
}

TEST(Environment, EchoRangeToAFlatSeabedIsTheSlantRange) {
  EnvironmentParams p;
  p.seabed_depth = 30.0;
  const Environment e(p, 0);
  EXPECT_DOUBLE_EQ(e.echo_range(Vector3(5, 5, 10), Vector3::UnitZ()), 20.0);
  const double c = std::cos(0.5), s = std::sin(0.5);
  EXPECT_NEAR(e.echo_range(Vector3(0, 0, 10), Vector3(s, 0, c)), 20.0 / c, 1e-12);
  EXPECT_EQ(e.echo_range(Vector3(0, 0, 10), Vector3::UnitX()), kInf);   // parallel to it
  EXPECT_EQ(e.echo_range(Vector3(0, 0, 10), -Vector3::UnitZ()), kInf);  // away from it
  EXPECT_EQ(e.echo_range(Vector3(0, 0, 31), Vector3::UnitX()), 0.0);    // below it
  EXPECT_EQ(Environment(EnvironmentParams{}, 0).echo_range(Vector3::Zero(), Vector3::UnitZ()),
            kInf);  // no seabed
}

TEST(Environment, EchoRangeAheadUpASlope) {
  // The seabed rises northwards at 1 in 10 from 30 m: looking north
  // horizontally from 10 m deep it is met where 30 − 0.1 x = 10, x = 200 m.
  EnvironmentParams p;
  p.seabed_depth = 30.0;
  p.seabed_slope = {-0.1, 0.0};
  const Environment e(p, 0);
  EXPECT_NEAR(e.echo_range(Vector3(0, 0, 10), Vector3::UnitX()), 200.0, 1e-9);
  EXPECT_EQ(e.echo_range(Vector3(0, 0, 10), -Vector3::UnitX()), kInf);  // downhill
}

// A cone's nearest echo: over a flat seabed 20 m below, a 10° cone pitched
// 45° down reaches it first along its steepest ray, 50° down: 20 / sin 50°.
// With no width it is the ray's range.
TEST(Environment, EchoRangeInAConeIsItsNearestRay) {
  EnvironmentParams p;
  p.seabed_depth = 30.0;
  p.obstacles = {{Vector3(40, 3, 10), 0.5}};
  const Environment e(p, 0);
  const Vector3 o(0, 0, 10);
  const double a = 45 * std::numbers::pi / 180, h = 5 * std::numbers::pi / 180;
  const Vector3 axis(std::cos(a), 0, std::sin(a));
  EXPECT_NEAR(e.echo_range_in_cone(o, axis, h), 20.0 / std::sin(a + h), 1e-9);
  EXPECT_NEAR(e.echo_range_in_cone(o, axis, 0.0), e.echo_range(o, axis), 1e-9);
  // Level, ahead: the sphere 4.3° off the axis is inside a 10° cone, not a 6° one.
  const double off = std::atan2(3.0, 40.0), d = std::hypot(40.0, 3.0);
  EXPECT_NEAR(e.echo_range_in_cone(o, Vector3::UnitX(), h), d - 0.5, 1e-9);
  const double narrow = e.echo_range_in_cone(o, Vector3::UnitX(), 3 * std::numbers::pi / 180);
  const double miss = d * std::sin(off - 3 * std::numbers::pi / 180);
  EXPECT_GT(miss, 0.5);  // its nearest ray passes 0.68 m from the centre: a miss
  // and what it meets is the seabed, along its lowest ray, 87° from the vertical
  EXPECT_NEAR(narrow, 20.0 / std::cos(87 * std::numbers::pi / 180), 1e-6);
  EXPECT_EQ(e.echo_range_in_cone(Vector3(40, 3, 10.2), Vector3::UnitX(), h), 0.0);  // inside
}

TEST(Environment, EchoRangeToTheNearestObstacle) {
  EnvironmentParams p;
  p.obstacles = {{Vector3(50, 0, 5), 2.0}, {Vector3(20, 0.5, 5), 1.0}, {Vector3(10, 10, 5), 3.0}};
  const Environment e(p, 0);
  // Along +x at y = 0, z = 5: the second sphere's near side, at x = 20 − √(1 − 0.25).
  EXPECT_NEAR(e.echo_range(Vector3(0, 0, 5), Vector3::UnitX()), 20.0 - std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(e.echo_range(Vector3(30, 0, 5), Vector3::UnitX()), 18.0, 1e-12);  // past it
  EXPECT_EQ(e.echo_range(Vector3(60, 0, 5), Vector3::UnitX()), kInf);           // all behind
  EXPECT_EQ(e.echo_range(Vector3(10, 11, 5), Vector3::UnitX()), 0.0);           // inside one
}

TEST(WaterColumn, LinearBetweenThePointsAndConstantBeyond) {
  EnvironmentParams p;
  p.water_column.points = {{2.0, 20.0, 34.0}, {12.0, 10.0, 36.0}, {22.0, 10.0, 37.0}};
  const Environment env(p, 0);
  EXPECT_EQ(env.water_at(0.0).temperature, 20.0);  // above the first point
  EXPECT_EQ(env.water_at(2.0).temperature, 20.0);
  EXPECT_DOUBLE_EQ(env.water_at(7.0).temperature, 15.0);
  EXPECT_DOUBLE_EQ(env.water_at(7.0).salinity, 35.0);
  EXPECT_DOUBLE_EQ(env.water_at(17.0).salinity, 36.5);
  EXPECT_EQ(env.water_at(500.0).temperature, 10.0);  // below the last
  EXPECT_EQ(env.water_at(500.0).salinity, 37.0);
  EXPECT_EQ(env.water_at(std::nan("")).temperature, 20.0);
}

TEST(WaterColumn, TheDefaultHasAThermocline) {
  const Environment env(EnvironmentParams{}, 0);
  EXPECT_GT(env.water_at(0.0).temperature - env.water_at(40.0).temperature, 3.0);
  EXPECT_NEAR(env.water_at(5.0).temperature, env.water_at(0.0).temperature, 0.5);  // mixed layer
}

}  // namespace
}  // namespace lauv::model
