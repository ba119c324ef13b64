// The example autopilot's mission reader (autopilot/mission.hpp) on fuzzed
// text; a controller file it names resolves against the shipped missions.
#include "config_reader_fuzzer.hpp"
#include "lauv/autopilot/mission.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lauv::fuzz::read_config(data, size, [](const std::string& text) {
    (void)lauv::autopilot::parse_mission(text, "fuzz", LAUV_SOURCE_DIR "/config/missions");
  });
}
