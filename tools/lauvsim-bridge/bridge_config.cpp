#include "bridge_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "lauv/drivers/topic_catalogue.hpp"

namespace lauv::bridge {
namespace {

template <class T>
T get(const YAML::Node& n, const char* key, const std::string& where) {
  try {
    return n[key].as<T>();
  } catch (const YAML::Exception& e) {
    throw ConfigError(where + "." + key + ": " + e.msg);
  }
}

dds::DomainConfig side(const YAML::Node& n, const char* name, const std::filesystem::path& base) {
  if (!n[name] || !n[name].IsMap())
    throw ConfigError(std::string("missing map '") + name + "' (domain and profile)");
  const YAML::Node s = n[name];
  dds::DomainConfig d;
  if (!s["domain"])
    throw ConfigError(std::string(name) + ".domain is missing");
  const long long id = get<long long>(s, "domain", name);
  if (id < 0 || id > 232)  // Cyclone's default port mapping ends at 232
    throw ConfigError(std::string(name) + ".domain " + std::to_string(id) +
                      " is out of range 0..232");
  d.domain_id = static_cast<std::uint32_t>(id);
  if (s["profile"]) {
    const std::filesystem::path p = get<std::string>(s, "profile", name);
    d.profile = p.is_absolute() || p.empty() ? p : base / p;
  }
  return d;
}

void add_routes(BridgeConfig& c, const YAML::Node& list, const char* key, ToWhere to) {
  if (!list)
    return;
  if (!list.IsSequence())
    throw ConfigError(std::string(key) + " must be a list of {topic, rate_hz}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
    const YAML::Node e = list[i];
    if (!e.IsMap() || !e["topic"] || !e["rate_hz"])
      throw ConfigError(where + ": needs topic and rate_hz");
    Route r;
    const std::string name = get<std::string>(e, "topic", where);
    r.spec = drivers::find_topic(name);
    if (r.spec == nullptr)
      throw ConfigError(where + ": '" + name +
                        "' is not a topic of the catalogue (docs/topics.md)");
    const bool daemon_side_publishes = r.spec->direction == dds::Direction::kDaemonPublishes;
    if ((to == ToWhere::kShore) != daemon_side_publishes)
      throw ConfigError(where + ": '" + name + "' goes the other way (the daemon " +
                        (daemon_side_publishes ? "publishes" : "subscribes to") + " it)");
    r.rate_hz = get<double>(e, "rate_hz", where);
    r.to = to;
    if (e["shore_qos"]) {
      const std::string q = get<std::string>(e, "shore_qos", where);
      if (q == "latched")
        r.far_qos = FarQos::kLatched;
      else if (q == "best_effort")
        r.far_qos = FarQos::kBestEffort;
      else
        throw ConfigError(where + ".shore_qos: '" + q + "' is neither latched nor best_effort");
    }
    c.routes.push_back(r);
  }
}

}  // namespace

BridgeConfig parse_config(const std::string& text, const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("not valid YAML: " + e.msg);
  }
  if (!root.IsMap())
    throw ConfigError("the configuration must be a YAML map");
  BridgeConfig c;
  if (root["vehicle"])
    c.vehicle = get<std::string>(root, "vehicle", "");
  c.vehicle_side = side(root, "vehicle_side", base_dir);
  c.shore_side = side(root, "shore_side", base_dir);
  if (root["budget_bytes_per_s"])
    c.budget_bytes_per_s = get<double>(root, "budget_bytes_per_s", "");
  if (root["report_period_s"])
    c.report_period_s = get<double>(root, "report_period_s", "");
  add_routes(c, root["to_shore"], "to_shore", ToWhere::kShore);
  add_routes(c, root["to_vehicle"], "to_vehicle", ToWhere::kVehicle);
  for (Route& r : c.routes)
    r.topic = dds::topic_name(*r.spec, c.vehicle);
  validate(c);
  return c;
}

BridgeConfig load_config(const std::filesystem::path& path) {
  std::ifstream f(path);
  if (!f)
    throw ConfigError("cannot read the bridge configuration '" + path.string() + "'");
  std::ostringstream s;
  s << f.rdbuf();
  try {
    return parse_config(s.str(), path.parent_path());
  } catch (const ConfigError& e) {
    throw ConfigError(path.string() + ": " + e.what());
  }
}

void validate(const BridgeConfig& c) {
  if (c.vehicle.empty() || c.vehicle.size() > 31)
    throw ConfigError("vehicle must be 1..31 characters (Header.vehicle is string<31>)");
  if (c.vehicle_side.domain_id == c.shore_side.domain_id)
    throw ConfigError("the vehicle and shore domains must differ (both are " +
                      std::to_string(c.vehicle_side.domain_id) + ")");
  if (!std::isfinite(c.budget_bytes_per_s) || c.budget_bytes_per_s < 0)
    throw ConfigError("budget_bytes_per_s must be finite and >= 0");
  if (!std::isfinite(c.report_period_s) || c.report_period_s < 0.1 || c.report_period_s > 3600)
    throw ConfigError("report_period_s must be within 0.1..3600");
  if (c.routes.empty())
    throw ConfigError("no topics to forward (to_shore and to_vehicle are both empty)");
  std::set<std::string> seen;
  for (const Route& r : c.routes) {
    if (!std::isfinite(r.rate_hz) || r.rate_hz <= 0 || r.rate_hz > 1000)
      throw ConfigError(r.topic + ": rate_hz must be within (0, 1000]");
    if (!seen.insert(r.topic).second)
      throw ConfigError(r.topic + " is listed twice");
  }
}

}  // namespace lauv::bridge
