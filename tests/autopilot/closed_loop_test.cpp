// The autopilot flying the default mission against the real dynamics
// (model::World with config/vehicles/lauv.yaml), with perfect sensors built
// from the world state. Tolerances are the targets, not the values
// measured (docs/autopilot.md gives those): depth within 0.3 m RMS in the
// holds, heading within a few degrees, fins always within the servo range,
// and the same run twice gives the same bits.
#include <gtest/gtest.h>

#include <cstdio>

#include "closed_loop_harness.hpp"

namespace lauv::autopilot {
namespace {

constexpr double kDeg = M_PI / 180.0;

Mission default_mission() {
  return load_mission(std::string(LAUV_SOURCE_DIR) + "/config/missions/dive-turn-surface.yaml");
}

void expect_flown_well(const testing::FlightResult& r) {
  ASSERT_EQ(r.status, MissionStatus::kComplete) << r.failure;
  ASSERT_EQ(r.phases.size(), 5u);
  for (const char* hold : {"hold", "hold-east"}) {
    const auto& p = *std::find_if(r.phases.begin(), r.phases.end(),
                                  [&](const PhaseRecord& x) { return x.name == hold; });
    std::printf("%-9s depth error RMS %.3f m max %.3f m, heading error RMS %.2f deg max %.2f deg\n",
                hold, p.depth.rms(), p.depth.max_abs, p.heading.rms() / kDeg,
                p.heading.max_abs / kDeg);
    EXPECT_GT(p.depth.samples, 60) << hold;  // 15 s − 8 s settling at 10 Hz
    EXPECT_LT(p.depth.rms(), 0.3) << hold;
    EXPECT_LT(p.depth.max_abs, 0.5) << hold;
    EXPECT_LT(p.heading.rms(), 2.0 * kDeg) << hold;
    EXPECT_LT(p.heading.max_abs, 3.0 * kDeg) << hold;
  }
  // About a minute: the dive takes ~10–15 s, the holds 30 s, turn and surfacing the rest.
  std::printf("mission time %.1f s, largest fin command %.1f deg\n", r.mission_time,
              r.max_fin / kDeg);
  EXPECT_GT(r.mission_time, 40.0);
  EXPECT_LT(r.mission_time, 100.0);
  EXPECT_LT(r.final_depth, 0.3);  // surfaced (mission surface_depth)
  EXPECT_LE(r.max_fin, 25.0 * kDeg + 1e-12);
}

TEST(ClosedLoop, FliesTheDefaultMissionWithSpeedFromRpm) {
  expect_flown_well(testing::fly(default_mission()));
}

TEST(ClosedLoop, FliesTheDefaultMissionWithSpeedFromDvl) {
  testing::FlightOptions o;
  o.dvl_lock = true;
  expect_flown_well(testing::fly(default_mission(), o));
}

TEST(ClosedLoop, HoldsTheNewHeadingAfterTheTurn) {
  double heading_at_end = 0.0;
  testing::FlightOptions o;
  o.on_control = [&](double, const model::VehicleState& s, const ControlOutput&) {
    heading_at_end = model::euler_from_quaternion(s.attitude)[2];
  };
  const testing::FlightResult r = testing::fly(default_mission(), o);
  ASSERT_EQ(r.status, MissionStatus::kComplete) << r.failure;
  EXPECT_NEAR(heading_at_end, 90.0 * kDeg, 3.0 * kDeg);  // from the world, not the estimate
}

TEST(ClosedLoop, IsDeterministic) {
  const testing::FlightResult a = testing::fly(default_mission());
  const testing::FlightResult b = testing::fly(default_mission());
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.mission_time, b.mission_time);
  testing::FlightOptions o;
  o.dvl_lock = true;  // a different sensor: a different flight, so the hash sees it
  EXPECT_NE(testing::fly(default_mission(), o).hash, a.hash);
}

TEST(ClosedLoop, A5HzControllerStillFliesIt) {
  testing::FlightOptions o;
  o.control_period_ticks = 20;
  const testing::FlightResult r = testing::fly(default_mission(), o);
  ASSERT_EQ(r.status, MissionStatus::kComplete) << r.failure;
  EXPECT_LT(r.depth.rms(), 0.3);
}

}  // namespace
}  // namespace lauv::autopilot
