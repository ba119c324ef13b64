// The devices of one vehicle, read from its device file (config/devices/
// lauv.yaml is the LAUV's): a profile per device of the catalogue
// (device_catalogue.hpp), each optional (a device whose section is absent is
// not simulated), and the actuator timing.
//
// The file's keys are the profiles' declarations (serialize() beside each
// profile): the reading is strict (model::ConfigReader) and the validation
// (model::ConfigValidator) checks every range, every rate against the loop's
// tick and every rule, each a ConfigFileError naming the file, the line and
// the key. docs/drivers.md lists every key, from these declarations.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>

#include "lauv/drivers/actuator_profile.hpp"
#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/model/config_field.hpp"
#include "lauv/platform/clock.hpp"

namespace lauv::drivers {

template <class List>
struct OptionalProfiles;
template <class... D>
struct OptionalProfiles<TypeList<D...>> {
  using type = std::tuple<std::optional<typename D::Profile>...>;
};

struct DeviceProfile {
  OptionalProfiles<Devices>::type sensors;  // one per device of the catalogue
  ActuatorProfile actuators;                // defaults when the section is absent
  std::string source;                       // the file it was read from

  /// The profile of device D (a catalogue entry); empty: not carried.
  template <class D>
  std::optional<typename D::Profile>& sensor() noexcept {
    return std::get<std::optional<typename D::Profile>>(sensors);
  }
  template <class D>
  const std::optional<typename D::Profile>& sensor() const noexcept {
    return std::get<std::optional<typename D::Profile>>(sensors);
  }
  /// Whether it has a profile for the device of stream `id`.
  bool carries(StreamId id) const noexcept {
    bool found = false;
    for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
      found = found || (stream_id<typename D::Message> == id && sensor<D>().has_value());
    });
    return found;
  }
};

template <class A>
void serialize(A& a, DeviceProfile& p) {
  for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
    a.section(D::name, p.template sensor<D>(), {.doc = D::summary});
  });
  a.section("actuators", p.actuators, {.doc = "the thruster and fin drivers"});
}

/// Reads and validates a device file. Rates are checked against
/// `tick_period` (the daemon's loop period); histogram files are relative to
/// the file's folder. Throws model::ConfigFileError.
DeviceProfile load_device_profile(const std::filesystem::path& path,
                                  platform::Duration tick_period = std::chrono::milliseconds(10));

/// Parses and validates YAML text (`source` names it in errors).
DeviceProfile parse_device_profile(std::string_view text, const std::string& source,
                                   const std::filesystem::path& base_dir,
                                   platform::Duration tick_period = std::chrono::milliseconds(10));

/// As a nested file of the daemon's configuration (validated against its loop period).
DeviceProfile read_device_file(const std::filesystem::path& path, model::ConfigOrigin& origin);
void validate_device_file(const DeviceProfile& profile, const model::ConfigOrigin& origin,
                          const model::ValidationContext& context);
inline constexpr model::NestedFile<DeviceProfile> kDeviceFile{read_device_file,
                                                              validate_device_file};

}  // namespace lauv::drivers
