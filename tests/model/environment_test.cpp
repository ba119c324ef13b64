#include "lauv/model/environment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lauv::model {
namespace {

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
  EXPECT_DOUBLE_EQ(e.altitude(12.5), 17.5);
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
