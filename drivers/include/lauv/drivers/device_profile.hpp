// The devices of one vehicle, read from its device file (config/devices/
// lauv.yaml is the LAUV's): a profile per sensor, each optional (a sensor
// whose section is absent is not simulated), and the actuator timing.
//
// The reading is strict (model::YamlSection): an unknown key, a wrong type, a
// negative sigma, a probability outside [0, 1], a rate that is not a whole
// number of loop ticks, a missing histogram file... are a ConfigFileError
// naming the file, the line and the key. docs/drivers.md lists every key.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "lauv/drivers/actuator_profile.hpp"
#include "lauv/drivers/altimeter_driver.hpp"
#include "lauv/drivers/depth_driver.hpp"
#include "lauv/drivers/dvl_driver.hpp"
#include "lauv/drivers/gps_driver.hpp"
#include "lauv/drivers/imu_driver.hpp"
#include "lauv/drivers/lbl_driver.hpp"
#include "lauv/model/yaml_reader.hpp"
#include "lauv/platform/clock.hpp"

namespace lauv::drivers {

struct DeviceProfile {
  std::optional<ImuProfile> imu;
  std::optional<DepthProfile> depth;
  std::optional<GpsProfile> gps;
  std::optional<LblProfile> lbl;
  std::optional<DvlProfile> dvl;
  std::optional<AltimeterProfile> altimeter;
  ActuatorProfile actuators;  // defaults when the section is absent
  std::string source;         // the file it was read from
};

/// The top-level keys of a device file (all optional), for a caller that
/// builds the YamlSection itself.
model::YamlSection::Keys device_profile_keys();

/// Reads a device file. Rates are checked against `tick_period` (the
/// daemon's loop period); histogram files are relative to the file's folder.
DeviceProfile load_device_profile(const std::filesystem::path& path,
                                  platform::Duration tick_period = std::chrono::milliseconds(10));

/// Parses YAML text (`source` names it in errors).
DeviceProfile parse_device_profile(std::string_view text, const std::string& source,
                                   const std::filesystem::path& base_dir,
                                   platform::Duration tick_period = std::chrono::milliseconds(10));

/// Parses a section made with device_profile_keys().
DeviceProfile parse_device_profile(const model::YamlSection& top,
                                   const std::filesystem::path& base_dir,
                                   platform::Duration tick_period = std::chrono::milliseconds(10));

}  // namespace lauv::drivers
