// The scenario reader (daemon/scenario.hpp) on fuzzed text, for the vehicles
// of the shipped daemon configuration.
#include "config_reader_fuzzer.hpp"
#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/scenario.hpp"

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
    for (const auto& e : s.events())
      FUZZ_CHECK(e.vehicle >= 0 && e.vehicle < static_cast<int>(shipped().vehicles.size()));
  });
}
