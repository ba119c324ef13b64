#include "lauv/daemon/daemon_config.hpp"

#include <cctype>
#include <set>

#include "lauv/model/config_reader.hpp"
#include "lauv/model/config_validator.hpp"
#include "lauv/platform/tick_rate.hpp"

namespace lauv::daemon {

model::VehicleState InitialState::state() const {
  model::Vector6 eta;
  eta << position, attitude;
  return model::state_from_eta(eta, velocity);
}

const VehicleConfig* find_vehicle(const std::vector<VehicleConfig>& vehicles,
                                  std::string_view name) noexcept {
  for (const VehicleConfig& v : vehicles) {
    if (v.name == name)
      return &v;
  }
  return nullptr;
}

model::WorldConfig world_config(const DaemonConfig& c) {
  model::WorldConfig w;
  w.step = static_cast<double>(c.loop.period.count()) * 1e-9;
  w.integrator = c.world.integrator;
  w.seabed_collision = c.world.seabed_collision;
  w.vehicle_collision = c.world.vehicle_collision;
  w.environment = c.environment;
  w.seed = c.seed;
  return w;
}

drivers::ActuatorDriverConfig actuator_config(const VehicleConfig& v, platform::Duration period) {
  const drivers::ActuatorProfile& a = v.devices.actuators;
  drivers::ActuatorDriverConfig c;
  c.thruster_timeout = a.command_timeout;
  c.fin_timeout = a.command_timeout;
  c.thruster_feedback_ticks = platform::ticks_per_event(a.thruster_feedback_rate_hz, period);
  c.fin_feedback_ticks = platform::ticks_per_event(a.fin_feedback_rate_hz, period);
  return c;
}

std::string duplicate_vehicle_problem(const std::vector<VehicleConfig>& v, std::size_t i) {
  for (std::size_t j = 0; j < i && i < v.size(); ++j)
    if (v[j].name == v[i].name)
      return "duplicate vehicle name '" + v[i].name + "'";
  return "";
}

std::string controllers_problem(const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (name.empty() || name.size() > 31)
      return "each name must be 1..31 characters";
    if (!seen.insert(name).second)
      return "duplicate controller '" + name + "'";
  }
  return "";
}

const char* to_string(RunMode mode) noexcept {
  switch (mode) {
    case RunMode::kRealtime:
      return "realtime";
    case RunMode::kFast:
      return "fast";
    case RunMode::kLockstep:
      return "lockstep";
  }
  return "?";
}

std::optional<RunMode> parse_run_mode(const std::string& text) {
  if (text == "realtime")
    return RunMode::kRealtime;
  if (text == "fast")
    return RunMode::kFast;
  if (text == "lockstep")
    return RunMode::kLockstep;
  return std::nullopt;
}

DaemonConfig read_daemon_config(const std::filesystem::path& path, model::ConfigOrigin& origin) {
  DaemonConfig c;
  model::ConfigReader::read_file(path, "configuration file", c, origin);
  c.source = origin.file;
  return c;
}

void validate(const DaemonConfig& config, const model::ConfigOrigin& origin) {
  // The device files' rates are checked against this configuration's tick.
  model::ConfigValidator::validate(config, origin, {.tick_period_ns = config.loop.period.count()});
}

DaemonConfig load_daemon_config(const std::filesystem::path& path) {
  model::ConfigOrigin origin;
  const DaemonConfig c = read_daemon_config(path, origin);
  validate(c, origin);
  return c;
}

DaemonConfig parse_daemon_config(const std::string& yaml, const std::string& source,
                                 const std::filesystem::path& base_dir) {
  model::ConfigOrigin origin;
  origin.file = source;
  origin.base_dir = base_dir;
  DaemonConfig c;
  model::ConfigReader::read(yaml, c, origin);
  c.source = source;
  validate(c, origin);
  return c;
}

}  // namespace lauv::daemon
