// lauvsim-bridge's configuration: its declaration is in bridge_config.hpp;
// here are the rules that need the topic catalogue and the loading entry points.
#include "bridge_config.hpp"

#include <system_error>

#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/model/config_reader.hpp"
#include "lauv/model/config_validator.hpp"

namespace lauv::bridge {

std::string route_problem(const std::string& topic, ToWhere to) {
  const dds::TopicSpec* spec = drivers::find_topic(topic);
  if (spec == nullptr)
    return "'" + topic + "' is not a topic of the catalogue (docs/topics.md)";
  const bool daemon_publishes = spec->direction == dds::Direction::kDaemonPublishes;
  if ((to == ToWhere::kShore) != daemon_publishes) {
    return "'" + topic + "' goes the other way (the daemon " +
           (daemon_publishes ? "publishes it: list it in to_shore"
                             : "subscribes to it: list it in to_vehicle") +
           ")";
  }
  return "";
}

std::string profile_problem(const std::filesystem::path& profile) {
  std::error_code ec;
  if (profile.empty() || std::filesystem::is_regular_file(profile, ec))
    return "";
  return "cannot read the Cyclone DDS profile '" + profile.string() + "'";
}

std::vector<Route> routes(const BridgeConfig& c) {
  std::vector<Route> out;
  auto add = [&](const auto& list, ToWhere to) {
    for (const auto& e : list) {
      Route r;
      r.spec = drivers::find_topic(e.topic);
      if (r.spec == nullptr)  // validate() refuses it; never forward half a configuration
        continue;
      r.topic = dds::topic_name(*r.spec, c.vehicle);
      r.rate_hz = e.rate_hz;
      r.to = to;
      if constexpr (requires { e.shore_qos; })
        r.far_qos = e.shore_qos;
      out.push_back(r);
    }
  };
  add(c.to_shore, ToWhere::kShore);
  add(c.to_vehicle, ToWhere::kVehicle);
  return out;
}

BridgeConfig read_config(const std::filesystem::path& path, model::ConfigOrigin& origin) {
  BridgeConfig c;
  model::ConfigReader::read_file(path, "bridge configuration", c, origin);
  return c;
}

void validate(const BridgeConfig& c, const model::ConfigOrigin& origin) {
  model::ConfigValidator::validate(c, origin);
}

BridgeConfig load_config(const std::filesystem::path& path) {
  model::ConfigOrigin origin;
  const BridgeConfig c = read_config(path, origin);
  validate(c, origin);
  return c;
}

BridgeConfig parse_config(const std::string& yaml_text, const std::string& source,
                          const std::filesystem::path& base_dir) {
  model::ConfigOrigin origin;
  origin.file = source;
  origin.base_dir = base_dir;
  BridgeConfig c;
  model::ConfigReader::read(yaml_text, c, origin);
  validate(c, origin);
  return c;
}

}  // namespace lauv::bridge
