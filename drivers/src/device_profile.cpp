#include "lauv/drivers/device_profile.hpp"

#include "lauv/model/config_reader.hpp"
#include "lauv/model/config_validator.hpp"

namespace lauv::drivers {
namespace {

model::ValidationContext at_tick(platform::Duration tick_period) {
  return {.tick_period_ns = tick_period.count()};
}

}  // namespace

DeviceProfile read_device_file(const std::filesystem::path& path, model::ConfigOrigin& origin) {
  DeviceProfile p;
  model::ConfigReader::read_file(path, "device file", p, origin);
  p.source = origin.file;
  return p;
}

void validate_device_file(const DeviceProfile& profile, const model::ConfigOrigin& origin,
                          const model::ValidationContext& context) {
  model::ConfigValidator::validate(profile, origin, context);
}

DeviceProfile parse_device_profile(std::string_view text, const std::string& source,
                                   const std::filesystem::path& base_dir,
                                   platform::Duration tick_period) {
  model::ConfigOrigin origin;
  origin.file = source;
  origin.base_dir = base_dir;
  DeviceProfile p;
  model::ConfigReader::read(text, p, origin);
  p.source = source;
  validate_device_file(p, origin, at_tick(tick_period));
  return p;
}

DeviceProfile load_device_profile(const std::filesystem::path& path,
                                  platform::Duration tick_period) {
  model::ConfigOrigin origin;
  const DeviceProfile p = read_device_file(path, origin);
  validate_device_file(p, origin, at_tick(tick_period));
  return p;
}

}  // namespace lauv::drivers
