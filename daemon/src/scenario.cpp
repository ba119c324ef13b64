#include "lauv/daemon/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "lauv/model/yaml_reader.hpp"

namespace lauv::daemon {

Scenario::Scenario(std::vector<ActuatorCommandEvent> events) : events_(std::move(events)) {
  std::stable_sort(events_.begin(), events_.end(),
                   [](const auto& a, const auto& b) { return a.sim_time_ns < b.sim_time_ns; });
}

Scenario Scenario::parse(const std::string& yaml, const std::string& source,
                         const std::vector<VehicleConfig>& vehicles) {
  using model::YamlSection;
  const YamlSection top = YamlSection::parse(yaml, source, {"commands"});
  std::vector<ActuatorCommandEvent> events;
  for (const YamlSection& c :
       top.sections("commands", {"t", "vehicle"}, {"thruster", "fins", "fins_deg"}, 0)) {
    ActuatorCommandEvent e;
    const double t = c.number("t");
    if (t < 0 || t > 1e7)
      c.fail("t", "must be 0..1e7 s of sim time");
    e.sim_time_ns = std::llround(t * 1e9);
    const std::string name = c.text("vehicle");
    const auto it = std::find_if(vehicles.begin(), vehicles.end(),
                                 [&](const VehicleConfig& v) { return v.name == name; });
    if (it == vehicles.end())
      c.fail("vehicle", "no vehicle named '" + name + "' in the configuration");
    e.vehicle = static_cast<int>(it - vehicles.begin());
    if (c.has("thruster")) {
      e.has_thruster = true;
      e.thruster = c.number("thruster");
      if (std::abs(e.thruster) > 1.0)
        c.fail("thruster", "must be in [-1, 1]");
    }
    if (c.has("fins") && c.has("fins_deg"))
      c.fail("fins_deg", "give fins or fins_deg, not both");
    if (c.has("fins") || c.has("fins_deg")) {
      const char* key = c.has("fins") ? "fins" : "fins_deg";
      const double scale = c.has("fins") ? 1.0 : M_PI / 180.0;
      const std::vector<double> f = c.numbers(key, model::kFinCount);
      for (int i = 0; i < model::kFinCount; ++i) {
        e.fins[i] = f[static_cast<std::size_t>(i)] * scale;
        if (std::abs(e.fins[i]) > it->params.fins.max_angle + 1e-12) {
          c.fail(key, "fin " + std::to_string(i) + " is beyond the servo limit of ±" +
                          std::to_string(it->params.fins.max_angle * 180.0 / M_PI) + "°");
        }
      }
      e.has_fins = true;
    }
    if (!e.has_thruster && !e.has_fins)
      c.fail("t", "a command needs thruster, fins or fins_deg");
    events.push_back(e);
  }
  return Scenario(std::move(events));
}

Scenario Scenario::load(const std::filesystem::path& path,
                        const std::vector<VehicleConfig>& vehicles) {
  return parse(model::read_config_file(path, "scenario file"), path.string(), vehicles);
}

std::span<const ActuatorCommandEvent> ScenarioPlayer::due(std::int64_t sim_time_ns) {
  const std::size_t first = next_;
  while (next_ < events_.size() && events_[next_].sim_time_ns <= sim_time_ns)
    ++next_;
  return {events_.data() + first, next_ - first};
}

}  // namespace lauv::daemon
