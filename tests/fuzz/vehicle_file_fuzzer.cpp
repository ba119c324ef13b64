// The vehicle file reader (model/vehicle_file.hpp) on fuzzed text.
#include "config_reader_fuzzer.hpp"
#include "lauv/model/vehicle_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lauv::fuzz::read_config(data, size, [](const std::string& text) {
    const lauv::model::VehicleParams p = lauv::model::parse_vehicle_yaml(text, "fuzz");
    FUZZ_CHECK(p.mass.mass > 0 && !p.name.empty());
  });
}
