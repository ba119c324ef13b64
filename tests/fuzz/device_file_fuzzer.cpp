// The device file reader (drivers/device_profile.hpp) on fuzzed text; nested
// files it names resolve against the shipped config/devices/.
#include "config_reader_fuzzer.hpp"
#include "lauv/drivers/device_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lauv::fuzz::read_config(data, size, [](const std::string& text) {
    (void)lauv::drivers::parse_device_profile(text, "fuzz", LAUV_SOURCE_DIR "/config/devices");
  });
}
