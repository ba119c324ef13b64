// Scenario files: what a valid one becomes (times in integer nanoseconds,
// degrees in radians, time order with file order kept for equal times), and
// each kind of bad entry as a ConfigFileError naming file, line and key.
#include "lauv/daemon/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config_text.hpp"
#include "lauv/model/yaml_reader.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;

class ScenarioFile : public ::testing::Test {
 protected:
  void SetUp() override {
    vehicles_ = parse_daemon_config(default_config_text(), "config.yaml", dir_.path()).vehicles;
    ASSERT_EQ(vehicles_.size(), 1u);
  }

  // Parses `text` and checks the error: line of `needle`, `key`, part of the problem.
  void expect_error(const std::string& text, const std::string& needle, const std::string& key,
                    const std::string& problem) {
    try {
      Scenario::parse(text, "scenario.yaml", vehicles_);
      ADD_FAILURE() << "accepted; expected " << key << ": " << problem;
    } catch (const model::ConfigFileError& e) {
      EXPECT_EQ(e.file(), "scenario.yaml") << e.what();
      EXPECT_EQ(e.line(), line_of(text, needle)) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
    }
  }

  TestDir dir_;
  std::vector<VehicleConfig> vehicles_;
};

TEST_F(ScenarioFile, EntriesBecomeEventsInTimeThenFileOrder) {
  const Scenario s = Scenario::parse(
      "commands:\n"
      "  - {t: 2.0, vehicle: lauv_1, thruster: 0.2}\n"
      "  - {t: 1.0, vehicle: lauv_1, thruster: -0.5}\n"
      "  - {t: 1.0, vehicle: lauv_1, fins_deg: [0, 8, 0, -8]}\n"
      "  - {t: 0.015, vehicle: lauv_1, fins: [0.1, 0, 0, 0], thruster: 1.0}\n",
      "scenario.yaml", vehicles_);
  const auto& e = s.events();
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].sim_time_ns, 15'000'000);
  EXPECT_TRUE(e[0].has_thruster && e[0].has_fins);
  EXPECT_DOUBLE_EQ(e[0].fins[0], 0.1);
  EXPECT_EQ(e[1].sim_time_ns, 1'000'000'000);  // the two t = 1.0 entries, in file order
  EXPECT_TRUE(e[1].has_thruster && !e[1].has_fins);
  EXPECT_DOUBLE_EQ(e[1].thruster, -0.5);
  EXPECT_EQ(e[2].sim_time_ns, 1'000'000'000);
  EXPECT_TRUE(e[2].has_fins && !e[2].has_thruster);
  EXPECT_DOUBLE_EQ(e[2].fins[1], 8.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(e[2].fins[3], -8.0 * M_PI / 180.0);
  EXPECT_EQ(e[3].sim_time_ns, 2'000'000'000);
  for (const auto& ev : e)
    EXPECT_EQ(ev.vehicle, 0);
}

TEST_F(ScenarioFile, PlayerHandsOutEachDueEventOnce) {
  const Scenario s({{100, 0, true, 0.1, false, {}},
                    {200, 0, true, 0.2, false, {}},
                    {200, 0, true, 0.3, false, {}}});
  ScenarioPlayer p(s);
  EXPECT_EQ(p.due(99).size(), 0u);
  const auto first = p.due(100);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_DOUBLE_EQ(first[0].thruster, 0.1);
  EXPECT_EQ(p.due(100).size(), 0u);  // not again
  const auto both = p.due(1000);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_DOUBLE_EQ(both[0].thruster, 0.2);
  EXPECT_DOUBLE_EQ(both[1].thruster, 0.3);
  EXPECT_EQ(p.due(1'000'000).size(), 0u);
}

TEST_F(ScenarioFile, UnknownVehicleNameIsNamed) {
  const std::string text =
      "commands:\n"
      "  - {t: 0.0, vehicle: lauv_1, thruster: 0.5}\n"
      "  - {t: 1.0, vehicle: lauv-9, thruster: 0.5}\n";
  expect_error(text, "lauv-9", "commands[1].vehicle", "no vehicle named 'lauv-9'");
}

TEST_F(ScenarioFile, ThrusterBeyondOneIsOutOfRange) {
  const std::string text =
      "commands:\n"
      "  - {t: 0.0, vehicle: lauv_1, thruster: 0.5}\n"
      "  - {t: 1.0, vehicle: lauv_1, thruster: 2.0}\n";
  expect_error(text, "thruster: 2.0", "commands[1].thruster", "[-1, 1]");
}

TEST_F(ScenarioFile, FinBeyondTheServoLimitIsOutOfRange) {
  // config/vehicles/lauv.yaml: max_angle_deg 25.
  const std::string text = "commands:\n  - {t: 0.0, vehicle: lauv_1, fins_deg: [0, 26, 0, 0]}\n";
  expect_error(text, "fins_deg", "commands[0].fins_deg", "fin 1 is beyond the servo limit");
}

TEST_F(ScenarioFile, CommandWithoutActuatorsIsAnError) {
  const std::string text = "commands:\n  - {t: 3.0, vehicle: lauv_1}\n";
  expect_error(text, "t: 3.0", "commands[0].t", "needs thruster, fins or fins_deg");
}

TEST_F(ScenarioFile, NegativeTimeIsOutOfRange) {
  const std::string text = "commands:\n  - {t: -1.0, vehicle: lauv_1, thruster: 0.1}\n";
  expect_error(text, "t: -1.0", "commands[0].t", "must be in [0, 10000000] s");
}

TEST_F(ScenarioFile, MissingFileIsNamed) {
  const auto path = dir_.path() / "none.yaml";
  try {
    Scenario::load(path, vehicles_);
    ADD_FAILURE() << "no error for a missing scenario";
  } catch (const model::ConfigFileError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.problem().find("cannot read the scenario file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lauv::daemon
