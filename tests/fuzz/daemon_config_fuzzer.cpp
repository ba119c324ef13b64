// The daemon's configuration reader (daemon/daemon_config.hpp) on fuzzed text,
// its vehicle and device files resolved against the shipped config/. What it
// accepts must also build the simulation (world, drivers) and step it, as
// lauvsimd --check-config does.
#include "config_reader_fuzzer.hpp"
#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/scenario.hpp"
#include "lauv/daemon/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lauv::fuzz::read_config(data, size, [](const std::string& text) {
    using namespace lauv::daemon;
    const DaemonConfig c = parse_daemon_config(text, "fuzz", LAUV_SOURCE_DIR "/config");
    if (c.vehicles.size() > 8)
      return;  // a swarm steps correctly but slowly: not this target's business
    const Scenario none;
    Simulation sim(c, none);
    for (int i = 0; i < 10; ++i)
      sim.step({}, nullptr);
    FUZZ_CHECK(!sim.failed());
  });
}
