// The shore bridge's configuration reader (tools/lauvsim-bridge) on fuzzed
// text, and the routes it derives from what it accepts.
#include "bridge_config.hpp"
#include "config_reader_fuzzer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lauv::fuzz::read_config(data, size, [](const std::string& text) {
    const auto c = lauv::bridge::parse_config(text, "fuzz", LAUV_SOURCE_DIR "/config/bridge");
    (void)lauv::bridge::routes(c);
  });
}
