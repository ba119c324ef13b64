// The lauvsimd binary on bad files, one kind of mistake per test: exit 78
// (EX_CONFIG) with "file:line: key: problem" on stderr, and nothing started:
// no trace file, no summary. Bad command lines exit 64.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;

class LauvsimdConfigError : public ::testing::Test {
 protected:
  // Runs the daemon as for a real start (not --check-config) with `config`
  // (and `scenario` if not empty); expects exit 78 and `message` on stderr.
  void expect_exit_78(const std::string& config, const std::string& message,
                      const std::string& scenario = "") {
    const auto config_path = dir_.write("config.yaml", config);
    std::vector<std::string> args{
        "--config", config_path.string(),         "--mode", "fast", "--duration", "1",
        "--trace",  (dir_ / "trace.csv").string()};
    if (!scenario.empty()) {
      args.push_back("--scenario");
      args.push_back(dir_.write("scenario.yaml", scenario).string());
    }
    const RunResult r = run_lauvsimd(dir_.path(), args);
    EXPECT_TRUE(r.status.exited && r.status.code == 78) << r.status.describe() << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos)
        << "expected: " << message << "\ngot: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "trace.csv")) << "started half-configured";
    EXPECT_EQ(state_hash_of(r.out), "") << r.out;
  }
  std::string config_path() const { return (dir_ / "config.yaml").string(); }
  // "<config.yaml>:<line of needle in text>: "
  std::string at(const std::string& text, const std::string& needle) const {
    return config_path() + ":" + std::to_string(line_of(text, needle)) + ": ";
  }

  TestDir dir_;
};

TEST_F(LauvsimdConfigError, ValidConfigurationRuns) {
  // The base of every error test below starts and exits 0.
  const auto config = dir_.write("config.yaml", default_config_text());
  const RunResult r =
      run_lauvsimd(dir_.path(), {"--config", config.string(), "--mode", "fast", "--duration", "1"});
  EXPECT_TRUE(r.status.exited && r.status.code == 0) << r.status.describe() << "\n" << r.err;
  EXPECT_EQ(state_hash_of(r.out).size(), 16u) << r.out;
}

// An output the run cannot write is found before the run, not after it
// (issue 16, point 6): exit 73 (EX_CANTCREAT) at once, nothing simulated.
TEST_F(LauvsimdConfigError, UnwritableJsonSummaryIsRefusedAtStart) {
  const auto config = dir_.write("config.yaml", default_config_text());
  const std::string bad = (dir_ / "no" / "such" / "dir" / "summary.json").string();
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = run_lauvsimd(dir_.path(), {"--config", config.string(), "--mode", "realtime",
                                                 "--duration", "30", "--json-summary", bad});
  EXPECT_TRUE(r.status.exited && r.status.code == 73)  // EX_CANTCREAT
      << r.status.describe() << "\n"
      << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10)) << "it ran first";
  EXPECT_NE(r.err.find("cannot write the JSON summary '" + bad + "'"), std::string::npos) << r.err;
  EXPECT_EQ(state_hash_of(r.out), "") << r.out;
}

TEST_F(LauvsimdConfigError, MalformedYaml) {
  const std::string text = set_key(default_config_text(), "  period_ms:", "10: 5");
  expect_exit_78(text, at(text, "period_ms: 10: 5") + "malformed YAML");
}

TEST_F(LauvsimdConfigError, UnknownKey) {
  const std::string text = replace_once(default_config_text(), "  priority:", "  prioriti:");
  expect_exit_78(text, at(text, "prioriti:") + "loop.prioriti: unknown key");
}

TEST_F(LauvsimdConfigError, MissingVehicles) {
  std::string text = default_config_text();
  const std::size_t from = text.find("\nvehicles:");
  const std::size_t to = text.find("\nlogging:");
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos && from < to);
  text.erase(from, to - from);
  expect_exit_78(text, config_path() + ":1: vehicles: missing key");
}

TEST_F(LauvsimdConfigError, StringForPeriod) {
  const std::string text = set_key(default_config_text(), "  period_ms:", "\"10\"");
  expect_exit_78(text, at(text, "period_ms: \"10\"") +
                           "loop.period_ms: expected a number, got the string '10'");
}

TEST_F(LauvsimdConfigError, Priority150) {
  const std::string text = set_key(default_config_text(), "  priority:", "150");
  expect_exit_78(text, at(text, "priority: 150") + "loop.priority: must be 1..99");
}

TEST_F(LauvsimdConfigError, ZeroPeriod) {
  const std::string text = set_key(default_config_text(), "  period_ms:", "0");
  expect_exit_78(text, at(text, "period_ms: 0") + "loop.period_ms: must be in [0.1, 1000] ms");
}

TEST_F(LauvsimdConfigError, NegativeDuration) {
  const std::string text = set_key(default_config_text(), "duration:", "-5");
  // --duration on the command line would override the file: leave it out.
  const auto config = dir_.write("config.yaml", text);
  const RunResult r = run_lauvsimd(dir_.path(), {"--config", config.string(), "--mode", "fast"});
  EXPECT_TRUE(r.status.exited && r.status.code == 78) << r.status.describe() << "\n" << r.err;
  const std::string message = at(text, "duration: -5") + "duration: must be in [0, 1000000000] s";
  EXPECT_NE(r.err.find(message), std::string::npos) << message << "\n" << r.err;
}

TEST_F(LauvsimdConfigError, UnknownMode) {
  const std::string text = set_key(default_config_text(), "mode:", "turbo");
  expect_exit_78(text, at(text, "mode: turbo") +
                           "mode: expected one of realtime, fast, lockstep, got 'turbo'");
}

TEST_F(LauvsimdConfigError, DuplicateVehicleName) {
  const std::string text = replace_once(
      default_config_text(), "\nlogging:",
      "\n  - name: lauv_1   # again\n    vehicle_file: " + kVehicleFile + "\n\nlogging:");
  expect_exit_78(text, at(text, "name: lauv_1   # again") +
                           "vehicles[1].name: duplicate vehicle name 'lauv_1'");
}

TEST_F(LauvsimdConfigError, MissingVehicleFile) {
  const std::string missing = (dir_ / "no-such-vehicle.yaml").string();
  const std::string text = replace_once(default_config_text(), kVehicleFile, missing);
  expect_exit_78(text, at(text, "vehicle_file: " + missing) + "vehicles[0].vehicle_file: " +
                           missing + ": cannot read the vehicle file");
}

TEST_F(LauvsimdConfigError, BadVehicleFile) {
  const std::string vehicle =
      replace_once(read_text(kVehicleFile), "  mass: 18.0 ", "  mass: -18.0 ");
  const auto vehicle_path = dir_.write("bad-vehicle.yaml", vehicle);
  const std::string text = replace_once(default_config_text(), kVehicleFile, vehicle_path.string());
  expect_exit_78(text, vehicle_path.string() + ":" +
                           std::to_string(line_of(vehicle, "  mass: -18.0")) +
                           ": mass.mass: must be > 0");
}

TEST_F(LauvsimdConfigError, ScenarioWithUnknownVehicle) {
  const std::string scenario =
      "commands:\n"
      "  - {t: 0.0, vehicle: lauv_1, thruster: 0.5}\n"
      "  - {t: 1.0, vehicle: lauv-9, thruster: 0.5}\n";
  expect_exit_78(
      default_config_text(),
      (dir_ / "scenario.yaml").string() + ":3: commands[1].vehicle: no vehicle named 'lauv-9'",
      scenario);
}

TEST_F(LauvsimdConfigError, ScenarioThrusterOutOfRange) {
  const std::string scenario =
      "commands:\n"
      "  - {t: 0.0, vehicle: lauv_1, thruster: 0.5}\n"
      "  - {t: 1.0, vehicle: lauv_1, thruster: 2.0}\n";
  expect_exit_78(default_config_text(),
                 (dir_ / "scenario.yaml").string() + ":3: commands[1].thruster: must be in [-1, 1]",
                 scenario);
}

// A file named on the command line is missing: EX_NOINPUT, naming the option.
// A file the configuration names is the configuration's error (78, above).
TEST_F(LauvsimdConfigError, MissingConfigurationFile) {
  const std::string missing = (dir_ / "nowhere.yaml").string();
  const RunResult r = run_lauvsimd(dir_.path(), {"--config", missing, "--mode", "fast"});
  EXPECT_TRUE(r.status.exited && r.status.code == 66) << r.status.describe() << "\n" << r.err;
  EXPECT_NE(r.err.find("--config: " + missing + ": no such file"), std::string::npos) << r.err;
}

TEST_F(LauvsimdConfigError, BadCommandLineExits64) {
  const auto config = dir_.write("config.yaml", default_config_text());
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--config", config.string(), "--mode", "turbo"},
        std::vector<std::string>{"--config", config.string(), "--duration", "-1"},
        std::vector<std::string>{"--config", config.string(), "--no-such-option"},
        std::vector<std::string>{"--mode", "fast"}}) {
    const RunResult r = run_lauvsimd(dir_.path(), args);
    EXPECT_TRUE(r.status.exited && r.status.code == 64)
        << args.back() << ": " << r.status.describe() << "\n"
        << r.err;
  }
}

}  // namespace
}  // namespace lauv::daemon
