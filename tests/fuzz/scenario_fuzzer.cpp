// The scenario reader (daemon/scenario.hpp) on fuzzed text, for the vehicles
// of the shipped daemon configuration; what it accepts then runs 100 ticks
// with its commands and faults, and the world must not fail.
#include <optional>
#include <stdexcept>

#include "config_reader_fuzzer.hpp"
#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/scenario.hpp"
#include "lauv/daemon/simulation.hpp"

namespace {
const lauv::daemon::DaemonConfig& shipped() {
  static const lauv::daemon::DaemonConfig c =
      lauv::daemon::load_daemon_config(LAUV_SOURCE_DIR "/config/lauvsimd.yaml");
  return c;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lauv::fuzz::read_config(data, size, [](const std::string& text) {
    const lauv::daemon::Scenario s =
        lauv::daemon::Scenario::parse(text, "fuzz", shipped().vehicles);
    const int vehicles = static_cast<int>(shipped().vehicles.size());
    for (const auto& e : s.events())
      FUZZ_CHECK(e.vehicle >= 0 && e.vehicle < vehicles);
    for (const auto& f : s.faults()) {
      FUZZ_CHECK(f.vehicle >= 0 && f.vehicle < vehicles);
      FUZZ_CHECK(lauv::drivers::fault_problem(
                     f, shipped().vehicles[static_cast<std::size_t>(f.vehicle)].params) == "");
    }
    std::optional<lauv::daemon::Simulation> sim;
    try {
      sim.emplace(shipped(), s);
    } catch (const std::invalid_argument&) {
      return;  // a fault shorter than a tick: refused when the run starts
    }
    for (int i = 0; i < 100; ++i)
      sim->step();
    FUZZ_CHECK(!sim->failed());
  });
}
