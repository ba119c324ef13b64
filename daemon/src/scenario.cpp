#include "lauv/daemon/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "lauv/model/config_reader.hpp"
#include "lauv/model/config_validator.hpp"

namespace lauv::daemon {

Scenario::Scenario(std::vector<ActuatorCommandEvent> events) : events_(std::move(events)) {
  std::stable_sort(events_.begin(), events_.end(),
                   [](const auto& a, const auto& b) { return a.sim_time_ns < b.sim_time_ns; });
}

namespace {

// The file's commands as events: each vehicle by its index, each fin within
// that vehicle's servo limit (what the file alone cannot know).
std::vector<ActuatorCommandEvent> events_of(const ScenarioFile& file,
                                            const model::ConfigOrigin& origin,
                                            const std::vector<VehicleConfig>& vehicles) {
  std::vector<ActuatorCommandEvent> events;
  for (std::size_t i = 0; i < file.commands.size(); ++i) {
    const ScenarioCommand& c = file.commands[i];
    const std::string entry = "commands[" + std::to_string(i) + "]";
    auto fail = [&](const std::string& key, const std::string& problem) {
      throw model::ConfigFileError(origin.file, origin.line(entry + "." + key), entry + "." + key,
                                   problem);
    };
    const auto it = std::find_if(vehicles.begin(), vehicles.end(),
                                 [&](const VehicleConfig& v) { return v.name == c.vehicle; });
    if (it == vehicles.end())
      fail("vehicle", "no vehicle named '" + c.vehicle + "' in the configuration");
    ActuatorCommandEvent e;
    e.sim_time_ns = std::llround(c.t * 1e9);
    e.vehicle = static_cast<int>(it - vehicles.begin());
    if (c.thruster) {
      e.has_thruster = true;
      e.thruster = *c.thruster;
    }
    if (!c.fins.empty()) {
      const std::string key = origin.line(entry + ".fins") != 0 ? "fins" : "fins_deg";
      for (int k = 0; k < model::kFinCount; ++k) {
        e.fins[k] = c.fins[static_cast<std::size_t>(k)];
        if (std::abs(e.fins[k]) > it->params.fins.max_angle + 1e-12) {
          fail(key, "fin " + std::to_string(k) + " is beyond the servo limit of ±" +
                        std::to_string(it->params.fins.max_angle * 180.0 / M_PI) + "°");
        }
      }
      e.has_fins = true;
    }
    events.push_back(e);
  }
  return events;
}

Scenario from(const ScenarioFile& file, const model::ConfigOrigin& origin,
              const std::vector<VehicleConfig>& vehicles) {
  model::ConfigValidator::validate(file, origin);
  return Scenario(events_of(file, origin, vehicles));
}

}  // namespace

Scenario Scenario::parse(const std::string& yaml, const std::string& source,
                         const std::vector<VehicleConfig>& vehicles) {
  model::ConfigOrigin origin;
  origin.file = source;
  ScenarioFile file;
  model::ConfigReader::read(yaml, file, origin);
  return from(file, origin, vehicles);
}

Scenario Scenario::load(const std::filesystem::path& path,
                        const std::vector<VehicleConfig>& vehicles) {
  model::ConfigOrigin origin;
  ScenarioFile file;
  model::ConfigReader::read_file(path, "scenario file", file, origin);
  return from(file, origin, vehicles);
}

std::span<const ActuatorCommandEvent> ScenarioPlayer::due(std::int64_t sim_time_ns) {
  const std::size_t first = next_;
  while (next_ < events_.size() && events_[next_].sim_time_ns <= sim_time_ns)
    ++next_;
  return {events_.data() + first, next_ - first};
}

}  // namespace lauv::daemon
