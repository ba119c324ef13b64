// load_daemon_config on bad files, one kind of mistake per test: each is a
// ConfigFileError naming the file, the line and the dotted key, so a user can
// fix the file without reading code. A bad vehicle file is a VehicleFileError
// naming the vehicle file.
#include "lauv/daemon/daemon_config.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "config_text.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;

struct Expected {
  std::string file;
  int line;
  std::string key;
  std::string problem;  // a part of the problem text
};

class DaemonConfigFile : public ::testing::Test {
 protected:
  // Writes `text` as config.yaml, loads it and checks the error against `e`.
  void expect_error(const std::string& text, const Expected& e) {
    const auto path = dir_.write("config.yaml", text);
    try {
      load_daemon_config(path);
      ADD_FAILURE() << "loaded without an error; expected " << e.key << ": " << e.problem;
    } catch (const model::VehicleFileError& err) {
      ADD_FAILURE() << "a vehicle file error, expected one in the configuration: " << err.what();
    } catch (const model::ConfigFileError& err) {
      EXPECT_EQ(err.file(), e.file.empty() ? path.string() : e.file) << err.what();
      EXPECT_EQ(err.line(), e.line) << err.what();
      EXPECT_EQ(err.key(), e.key) << err.what();
      EXPECT_NE(err.problem().find(e.problem), std::string::npos) << err.what();
    }
  }

  TestDir dir_;
};

TEST_F(DaemonConfigFile, ShippedDefaultLoads) {
  // The base of every error test below is a valid file.
  const DaemonConfig c = load_daemon_config(dir_.write("config.yaml", default_config_text()));
  EXPECT_EQ(c.mode, RunMode::kRealtime);
  EXPECT_EQ(c.loop.period, std::chrono::milliseconds(10));
  EXPECT_EQ(c.loop.priority, 80);
  EXPECT_EQ(c.loop.realtime, RealtimeRequirement::kDegrade);
  ASSERT_EQ(c.vehicles.size(), 1u);
  EXPECT_EQ(c.vehicles[0].name, "lauv_1");
  EXPECT_EQ(c.vehicles[0].vehicle_file, kVehicleFile);
  EXPECT_DOUBLE_EQ(c.vehicles[0].params.mass.mass, 18.0);  // config/vehicles/lauv.yaml
  EXPECT_DOUBLE_EQ(world_config(c).step, 0.01);
}

TEST_F(DaemonConfigFile, RelativeVehicleFileIsFoundNextToTheConfiguration) {
  dir_.write("vehicles/lauv.yaml", read_text(kVehicleFile));
  const std::string text = replace_once(default_config_text(), kVehicleFile, "vehicles/lauv.yaml");
  const DaemonConfig c = load_daemon_config(dir_.write("config.yaml", text));
  ASSERT_EQ(c.vehicles.size(), 1u);
  EXPECT_EQ(c.vehicles[0].vehicle_file, dir_.path() / "vehicles/lauv.yaml");
}

TEST_F(DaemonConfigFile, MalformedYamlNamesTheLine) {
  const std::string text = set_key(default_config_text(), "  period_ms:", "10: 5");
  expect_error(text, {"", line_of(text, "period_ms: 10: 5"), "", "malformed YAML"});
}

TEST_F(DaemonConfigFile, UnknownKeyNamesTheKey) {
  const std::string text = replace_once(default_config_text(), "  priority:", "  prioriti:");
  expect_error(text, {"", line_of(text, "prioriti:"), "loop.prioriti", "unknown key"});
}

TEST_F(DaemonConfigFile, MissingVehiclesIsNamed) {
  std::string text = default_config_text();
  const std::size_t from = text.find("\nvehicles:");
  const std::size_t to = text.find("\nlogging:");
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos && from < to);
  text.erase(from, to - from);
  // A missing key is reported at the mapping that lacks it: the file's top.
  expect_error(text, {"", 1, "vehicles", "missing"});
}

TEST_F(DaemonConfigFile, StringForPeriodIsAWrongType) {
  const std::string text = set_key(default_config_text(), "  period_ms:", "\"10\"");
  expect_error(text, {"", line_of(text, "period_ms: \"10\""), "loop.period_ms",
                      "expected a number, got the string '10'"});
}

TEST_F(DaemonConfigFile, Priority150IsOutOfRange) {
  const std::string text = set_key(default_config_text(), "  priority:", "150");
  expect_error(text, {"", line_of(text, "priority: 150"), "loop.priority", "1..99"});
}

TEST_F(DaemonConfigFile, ZeroPeriodIsOutOfRange) {
  const std::string text = set_key(default_config_text(), "  period_ms:", "0");
  expect_error(text,
               {"", line_of(text, "period_ms: 0"), "loop.period_ms", "must be in [0.1, 1000] ms"});
}

TEST_F(DaemonConfigFile, NegativeDurationIsOutOfRange) {
  const std::string text = set_key(default_config_text(), "duration:", "-1");
  expect_error(text,
               {"", line_of(text, "duration: -1"), "duration", "must be in [0, 1000000000] s"});
}
TEST_F(DaemonConfigFile, InitialSpeedBeyondAnyAuvIsOutOfRange) {
  // 1e200 m/s is finite but its u|u| damping overflows: refused before it reaches the state.
  const std::string text =
      set_key(default_config_text(), "      velocity:", "[1e200, 0.0, 0.0, 0.0, 0.0, 0.0]");
  expect_error(
      text, {"", line_of(text, "velocity: [1e200"), "vehicles[0].initial.velocity", "[-20, 20]"});
}

TEST_F(DaemonConfigFile, UnknownModeListsTheModes) {
  const std::string text = set_key(default_config_text(), "mode:", "turbo");
  expect_error(text, {"", line_of(text, "mode: turbo"), "mode",
                      "expected one of realtime, fast, lockstep, got 'turbo'"});
}

TEST_F(DaemonConfigFile, DuplicateVehicleNameNamesTheSecondEntry) {
  const std::string text = replace_once(
      default_config_text(), "\nlogging:",
      "\n  - name: lauv_1   # again\n    vehicle_file: " + kVehicleFile + "\n\nlogging:");
  expect_error(text, {"", line_of(text, "name: lauv_1   # again"), "vehicles[1].name",
                      "duplicate vehicle name 'lauv_1'"});
}

TEST_F(DaemonConfigFile, MissingVehicleFileNamesTheEntryAndThePath) {
  const std::string missing = (dir_.path() / "no-such-vehicle.yaml").string();
  const std::string text = replace_once(default_config_text(), kVehicleFile, missing);
  expect_error(
      text, {"", line_of(text, "vehicle_file: " + missing), "vehicles[0].vehicle_file", missing});
}

TEST_F(DaemonConfigFile, BadVehicleFileNamesTheVehicleFile) {
  const std::string vehicle =
      replace_once(read_text(kVehicleFile), "  mass: 18.0 ", "  mass: -18.0 ");
  const auto vehicle_path = dir_.write("bad-vehicle.yaml", vehicle);
  const auto path = dir_.write(
      "config.yaml", replace_once(default_config_text(), kVehicleFile, vehicle_path.string()));
  try {
    load_daemon_config(path);
    ADD_FAILURE() << "a vehicle with negative mass was accepted";
  } catch (const model::VehicleFileError& e) {
    EXPECT_EQ(e.file(), vehicle_path.string()) << e.what();
    EXPECT_EQ(e.line(), line_of(vehicle, "  mass: -18.0")) << e.what();
    EXPECT_EQ(e.key(), "mass.mass") << e.what();
    EXPECT_NE(std::string(e.what()).find("must be > 0"), std::string::npos) << e.what();
  }
}

TEST_F(DaemonConfigFile, MissingConfigurationFileIsNamed) {
  const auto path = dir_.path() / "nowhere.yaml";
  try {
    load_daemon_config(path);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const model::ConfigFileError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.problem().find("cannot read the configuration file"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lauv::daemon
