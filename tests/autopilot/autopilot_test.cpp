// The mission sequencing and scoring of the Autopilot, with hand-made
// estimates: phases end on their conditions, a timeout fails the mission with
// its phase named, scoring starts after the settling time, and a finished
// mission commands thrust 0 and neutral fins.
#include "lauv/autopilot/autopilot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lauv::autopilot {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

Mission two_phase_mission() {
  return parse_mission(R"(settle_time: 2
phases:
  - {name: dive, speed: 1.5, depth: 5, heading_deg: 0, until: depth_reached, timeout: 30}
  - {name: hold, speed: 1.5, depth: 5, heading_deg: 0, duration: 10, score: true}
  - {name: up, speed: 1.0, depth: 0, heading_deg: 0, until: surfaced, timeout: 30}
)",
                       "t.yaml");
}

Estimate at_depth(double d) {
  Estimate e;
  e.depth = d;
  e.speed = 1.5;
  e.speed_source = SpeedSource::kRpm;
  return e;
}

TEST(Autopilot, PhasesFollowTheirEndConditions) {
  Autopilot ap(two_phase_mission(), PlantModel{});
  ap.step(at_depth(0.5), 100 * kS);  // starts at sim time 100 s
  EXPECT_EQ(ap.phase_index(), 0u);
  ap.step(at_depth(4.6), 110 * kS);  // 0.4 m short: tolerance 0.3
  EXPECT_EQ(ap.phase_index(), 0u);
  ap.step(at_depth(4.8), 111 * kS);
  EXPECT_EQ(ap.phase_index(), 1u);
  ap.step(at_depth(5.0), 120 * kS);  // 9 s into hold
  EXPECT_EQ(ap.phase_index(), 1u);
  ap.step(at_depth(5.0), 121 * kS);  // 10 s
  EXPECT_EQ(ap.phase_index(), 2u);
  const ControlOutput c = ap.step(at_depth(0.29), 130 * kS);
  EXPECT_EQ(ap.status(), MissionStatus::kComplete);
  EXPECT_DOUBLE_EQ(ap.mission_time(), 30.0);
  EXPECT_DOUBLE_EQ(c.demand.thruster, 0.0);
  for (double f : c.demand.fins)
    EXPECT_DOUBLE_EQ(f, 0.0);
  ASSERT_EQ(ap.phases().size(), 3u);
  EXPECT_DOUBLE_EQ(ap.phases()[1].start, 11.0);
  EXPECT_DOUBLE_EQ(ap.phases()[1].end, 21.0);
}

TEST(Autopilot, ScoresOnlyAfterTheSettlingTime) {
  Autopilot ap(two_phase_mission(), PlantModel{});
  ap.step(at_depth(4.9), 0);  // dive ends at once; hold starts at 0
  ASSERT_EQ(ap.phase_index(), 1u);
  ap.step(at_depth(4.0), 1 * kS);  // within settle_time: not counted
  ap.step(at_depth(5.3), 2 * kS);  // +0.3
  ap.step(at_depth(4.6), 3 * kS);  // −0.4
  const ErrorStats d = ap.depth_error();
  EXPECT_EQ(d.samples, 2);
  EXPECT_NEAR(d.rms(), std::sqrt((0.09 + 0.16) / 2), 1e-12);
  EXPECT_NEAR(d.max_abs, 0.4, 1e-12);
}

TEST(Autopilot, TimeoutFailsTheMissionNamingThePhase) {
  Autopilot ap(two_phase_mission(), PlantModel{});
  ap.step(at_depth(0.5), 0);
  ap.step(at_depth(1.0), 30 * kS);
  EXPECT_EQ(ap.status(), MissionStatus::kRunning);
  const ControlOutput c = ap.step(at_depth(1.0), 31 * kS);
  EXPECT_EQ(ap.status(), MissionStatus::kFailed);
  EXPECT_NE(ap.failure().find("'dive'"), std::string::npos) << ap.failure();
  EXPECT_DOUBLE_EQ(c.demand.thruster, 0.0);
}

TEST(Autopilot, SameEstimatesGiveTheSameCommands) {
  Autopilot a(two_phase_mission(), PlantModel{}), b(two_phase_mission(), PlantModel{});
  for (int i = 0; i < 50; ++i) {
    Estimate e = at_depth(0.5 + 0.1 * i);
    e.pitch = 0.01 * std::sin(i);
    e.heading = 0.1 * i;
    const ControlOutput ca = a.step(e, i * kS / 10), cb = b.step(e, i * kS / 10);
    EXPECT_EQ(ca.demand.thruster, cb.demand.thruster);
    EXPECT_EQ(ca.demand.fins, cb.demand.fins);
  }
}

}  // namespace
}  // namespace lauv::autopilot
