// The mission file loader: the default mission reads as its text says, and
// each kind of bad file is refused with the file, the line and the key.
#include "lauv/autopilot/mission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace lauv::autopilot {
namespace {

const char* kGood = R"(name: test
phases:
  - name: dive
    speed: 1.5
    depth: 5.0
    heading_deg: 0.0
    until: depth_reached
    timeout: 40
  - name: surface
    speed: 1.0
    depth: 0.0
    heading_deg: -90
    until: surfaced
)";

// Parses `yaml`, expecting a MissionFileError at `line` naming `key` and
// containing `words`.
void expect_error(const std::string& yaml, int line, const std::string& key,
                  const std::string& words) {
  try {
    parse_mission(yaml, "m.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const MissionFileError& e) {
    EXPECT_EQ(e.file(), "m.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("m.yaml:" + std::to_string(line)), std::string::npos)
        << e.what();
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Mission, DefaultMissionReadsAsWritten) {
  const Mission m =
      load_mission(std::string(LAUV_SOURCE_DIR) + "/config/missions/dive-turn-surface.yaml");
  EXPECT_EQ(m.name, "dive-turn-surface");
  EXPECT_DOUBLE_EQ(m.settle_time, 8.0);
  EXPECT_DOUBLE_EQ(m.heading_tolerance, 5.0 * M_PI / 180.0);
  ASSERT_EQ(m.phases.size(), 5u);
  EXPECT_EQ(m.phases[0].name, "dive");
  EXPECT_EQ(m.phases[0].end, PhaseEnd::kDepthReached);
  EXPECT_DOUBLE_EQ(m.phases[0].depth, 5.0);
  EXPECT_DOUBLE_EQ(m.phases[0].speed, 1.5);
  EXPECT_DOUBLE_EQ(m.phases[0].timeout, 40.0);
  EXPECT_TRUE(m.phases[1].score);
  EXPECT_EQ(m.phases[1].end, PhaseEnd::kTime);
  EXPECT_DOUBLE_EQ(m.phases[1].duration, 15.0);
  EXPECT_NEAR(m.phases[3].heading, M_PI / 2, 1e-15);
  EXPECT_EQ(m.phases[4].end, PhaseEnd::kSurfaced);
  EXPECT_DOUBLE_EQ(m.phases[4].depth, 0.0);
  // Its controller file, beside it.
  EXPECT_EQ(m.controller,
            std::filesystem::path(LAUV_SOURCE_DIR) / "config/missions/lauv-controller.yaml");
}

TEST(Mission, DefaultsAndHeadingWrap) {
  const Mission m = parse_mission(kGood, "m.yaml");
  EXPECT_DOUBLE_EQ(m.settle_time, 10.0);
  EXPECT_DOUBLE_EQ(m.depth_tolerance, 0.3);
  EXPECT_DOUBLE_EQ(m.surface_depth, 0.3);
  EXPECT_DOUBLE_EQ(m.heading_tolerance, 5.0 * M_PI / 180.0);
  EXPECT_TRUE(m.controller.empty());  // none named: the autopilot's compiled-in LAUV
  EXPECT_NEAR(m.phases[1].heading, 1.5 * M_PI, 1e-12);  // −90° is 270°
  EXPECT_DOUBLE_EQ(m.phases[1].timeout, 120.0);         // default timeout
  EXPECT_FALSE(m.phases[1].score);
}

TEST(Mission, UnknownKeyIsRefusedWithItsLine) {
  expect_error(replace(kGood, "    timeout: 40\n", "    timeout: 40\n    dept: 3\n"), 9,
               "phases[0].dept", "unknown key");
  expect_error(std::string("settle: 3\n") + kGood, 1, "settle", "unknown key");
}

TEST(Mission, MissingKeyIsRefused) {
  expect_error(replace(kGood, "    speed: 1.0\n", ""), 9, "phases[1].speed",
               "");  // the item's line
  expect_error("name: x\n", 1, "phases", "");
}

TEST(Mission, WrongTypeAndNonFiniteAreRefused) {
  expect_error(replace(kGood, "depth: 5.0", "depth: deep"), 5, "phases[0].depth", "deep");
  expect_error(replace(kGood, "depth: 5.0", "depth: .nan"), 5, "phases[0].depth", "");
  expect_error(replace(kGood, "until: depth_reached", "until: later"), 7, "phases[0].until",
               "depth_reached");
  expect_error("name: x\nphases: 3\n", 2, "phases", "sequence");
}

TEST(Mission, OutOfRangeValuesAreRefused) {
  expect_error(replace(kGood, "speed: 1.5", "speed: 7"), 4, "phases[0].speed", "m/s");
  expect_error(replace(kGood, "speed: 1.5", "speed: -1"), 4, "phases[0].speed", "m/s");
  expect_error(replace(kGood, "depth: 5.0", "depth: -2"), 5, "phases[0].depth", "m");
  expect_error(replace(kGood, "heading_deg: 0.0", "heading_deg: 720"), 6, "phases[0].heading_deg",
               "deg");
  expect_error(replace(kGood, "timeout: 40", "timeout: 0"), 8, "phases[0].timeout", "s");
}

TEST(Mission, EndConditionsMustBeConsistent) {
  // A timed phase needs a duration and has no timeout; a conditional one the reverse.
  expect_error(replace(kGood, "    until: depth_reached\n    timeout: 40\n", "    until: time\n"),
               7, "phases[0].until", "duration");
  expect_error(replace(kGood, "    until: depth_reached\n", "    duration: 10\n"), 8,
               "phases[0].timeout", "condition");
  expect_error(replace(kGood, "    timeout: 40\n", "    timeout: 40\n    duration: 3\n"), 9,
               "phases[0].duration", "timeout");
  // Surfaced ends the mission: last phase only, aiming at the surface.
  expect_error(replace(kGood, "until: depth_reached", "until: surfaced"), 5, "phases[0].depth",
               "surface");
  expect_error(
      std::string(kGood) + "  - {name: again, speed: 1, depth: 1, heading_deg: 0, duration: 3}\n",
      13, "phases[1].until", "last phase");  // the surfaced phase, not the new one
  // A depth change needs way on.
  expect_error(replace(kGood, "speed: 1.5", "speed: 0"), 4, "phases[0].speed", "speed > 0");
}

TEST(Mission, DuplicatesAndEmptinessAreRefused) {
  expect_error(replace(kGood, "name: surface", "name: dive"), 9, "phases[1].name", "twice");
  expect_error(replace(kGood, "    speed: 1.0\n", "    speed: 1.0\n    speed: 2.0\n"), 11,
               "phases[1].speed", "duplicate");
  expect_error("phases: []\n", 1, "phases", "at least 1");
}

TEST(Mission, MalformedYamlAndMissingFileNameTheFile) {
  try {
    parse_mission("phases: [\n", "m.yaml");
    FAIL();
  } catch (const MissionFileError& e) {
    EXPECT_EQ(e.file(), "m.yaml");
    EXPECT_GT(e.line(), 0);
  }
  try {
    load_mission("/nonexistent/mission.yaml");
    FAIL();
  } catch (const MissionFileError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/mission.yaml");
    EXPECT_NE(std::string(e.what()).find("mission file"), std::string::npos);
  }
}

}  // namespace
}  // namespace lauv::autopilot
