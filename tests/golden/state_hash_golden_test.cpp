// The state hash of one fixed, deterministic run compared with a golden value
// recorded for the architecture the test was built for
// (tests/golden/state_hash.<CMAKE_SYSTEM_PROCESSOR>). The other determinism
// tests compare two runs of the same build with each other; this one also
// catches a change of the numbers themselves between builds: a different
// compiler, flags, Eigen or ODE, or an edit to the model or step order.
//
// The value is per architecture (docs/arm64.md): our own code is built with
// -ffp-contract=off, but Debian's arm64 libode and libm are built with GCC's
// default -ffp-contract=fast, which fuses multiply-adds on aarch64 (x86-64's
// baseline has no FMA), so the same run gives other bits there.
//
// When this fails the numerics changed. If that was intended (a model fix, a
// new ODE), re-record the value of every architecture from the failure message
// ("measured ..."): natively on x86-64 (`ctest -R golden` in build/release)
// and under qemu for aarch64 (`make test-arm64`), write each into its file and
// say why in the commit. Never re-record to silence an unexplained change.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/scenario.hpp"
#include "lauv/daemon/simulation.hpp"

namespace lauv::daemon {
namespace {

// Two LAUVs from the shipped vehicle and device files, a random current (so
// the seeded Gauss-Markov stream is covered), and open-loop commands that
// dive, turn and climb. Written out in full here rather than derived from
// config/lauvsimd.yaml, so that editing the shipped defaults does not move the
// golden value; the vehicle file's parameters are part of the numerics and do.
const char* const kConfig = R"(mode: fast
seed: 7
loop:
  period_ms: 10
world:
  integrator: ode
environment:
  current:
    mean_ned: [0.2, -0.1, 0.0]
    sigma: 0.05
    time_constant: 60.0
  seabed_depth: 40.0
vehicles:
  - name: lauv_1
    vehicle_file: vehicles/lauv.yaml
    devices: devices/lauv.yaml
    origin: {latitude_deg: 41.1850, longitude_deg: -8.7060, altitude_m: 0.0}
    initial:
      position: [0.0, 0.0, 0.5]
      attitude_deg: [0.0, 0.0, 0.0]
      velocity: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rpm: 0.0
  - name: lauv_2
    vehicle_file: vehicles/lauv.yaml
    devices: devices/lauv.yaml
    origin: {latitude_deg: 41.1850, longitude_deg: -8.7060, altitude_m: 0.0}
    initial:
      position: [20.0, 5.0, 2.0]
      attitude_deg: [2.0, -5.0, 90.0]
      velocity: [0.5, 0.0, 0.0, 0.0, 0.0, 0.0]
      rpm: 300.0
dds:
  enabled: false
)";

const char* const kScenario = R"(commands:
  - {t: 0.0, vehicle: lauv_1, thruster: 0.77}
  - {t: 0.0, vehicle: lauv_2, thruster: 0.5}
  - {t: 5.0, vehicle: lauv_1, fins_deg: [0, 8, 0, 8]}
  - {t: 8.0, vehicle: lauv_2, fins_deg: [10, 0, 10, 0]}
  - {t: 15.0, vehicle: lauv_1, fins_deg: [0, 0, 0, 0]}
  - {t: 20.0, vehicle: lauv_1, fins_deg: [0, -8, 0, -8]}
  - {t: 22.0, vehicle: lauv_2, fins_deg: [-6, 4, -6, 4]}
  - {t: 28.0, vehicle: lauv_1, fins_deg: [0, 0, 0, 0]}
  - {t: 30.0, vehicle: lauv_1, thruster: 0.0}
)";

constexpr std::int64_t kTicks = 4000;  // 40 s of sim time at 100 Hz

std::string golden_file() {
  return std::string(LAUV_SOURCE_DIR) + "/tests/golden/state_hash." + LAUV_TARGET_PROCESSOR;
}

// The first whitespace-separated word of the file; lines starting with '#' are comments.
std::string read_golden(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string word;
    if (words >> word && word[0] != '#')
      return word;
  }
  return "";
}

TEST(GoldenStateHash, FixedRunMatchesTheValueRecordedForThisArchitecture) {
  const std::filesystem::path config_dir = std::filesystem::path(LAUV_SOURCE_DIR) / "config";
  const DaemonConfig config = parse_daemon_config(kConfig, "golden-config.yaml", config_dir);
  ASSERT_EQ(config.vehicles.size(), 2u);
  const Scenario scenario = Scenario::parse(kScenario, "golden-scenario.yaml", config.vehicles);
  ASSERT_EQ(scenario.events().size(), 9u);

  Simulation sim(config, scenario);
  while (sim.tick() < kTicks)
    sim.step();
  ASSERT_FALSE(sim.failed()) << "non-finite state at tick " << sim.failed_tick();
  EXPECT_EQ(sim.commands_applied(), 9);
  // The run did something: lauv_1 dived and climbed, lauv_2 turned.
  EXPECT_GT(sim.world().state(0).position.norm(), 20.0);
  EXPECT_GT(sim.world().state(1).position.norm(), 20.0);

  const std::string measured = sim.state_hash().hex();
  const std::string path = golden_file();
  const std::string golden = read_golden(path);
  ASSERT_FALSE(golden.empty()) << "no golden value for " << LAUV_TARGET_PROCESSOR << " in " << path
                               << "; measured " << measured
                               << " (record it there, see this test's header)";
  EXPECT_EQ(measured, golden) << "the numerics changed on " << LAUV_TARGET_PROCESSOR
                              << ": measured " << measured << ", golden " << golden << " (" << path
                              << "); see this test's header before re-recording";
}

}  // namespace
}  // namespace lauv::daemon
