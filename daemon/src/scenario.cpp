#include "lauv/daemon/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "lauv/daemon/fault_request.hpp"
#include "lauv/model/config_reader.hpp"
#include "lauv/model/config_validator.hpp"

namespace lauv::daemon {

Scenario::Scenario(std::vector<ActuatorCommandEvent> events, std::vector<drivers::FaultSpec> faults)
    : events_(std::move(events)), faults_(std::move(faults)) {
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
    const VehicleConfig* it = find_vehicle(vehicles, c.vehicle);
    if (it == nullptr)
      fail("vehicle", "no vehicle named '" + c.vehicle + "' in the configuration");
    ActuatorCommandEvent e;
    e.sim_time_ns = std::llround(c.t * 1e9);
    e.vehicle = static_cast<int>(it - vehicles.data());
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

// Where each of drivers::fault_parameters() is in the file's struct.
struct ParameterMember {
  const char* key;
  std::optional<double> ScenarioFault::*member;
};
constexpr ParameterMember kParameterMembers[] = {
    {"bias", &ScenarioFault::bias},
    {"drift", &ScenarioFault::drift},
    {"sigma", &ScenarioFault::sigma},
    {"magnitude", &ScenarioFault::magnitude},
    {"spike_rate", &ScenarioFault::spike_rate},
    {"delay", &ScenarioFault::delay},
    {"angle_deg", &ScenarioFault::angle},
    {"max_angle_deg", &ScenarioFault::max_angle},
    {"max_rate_deg_s", &ScenarioFault::max_rate},
    {"efficiency", &ScenarioFault::efficiency},
    {"rpm", &ScenarioFault::rpm},
    {"leak_rate", &ScenarioFault::leak_rate},
};

const std::optional<double>& parameter(const ScenarioFault& f, const char* key) {
  for (const ParameterMember& m : kParameterMembers) {
    if (std::string_view(key) == m.key)
      return f.*(m.member);
  }
  throw std::logic_error(std::string("a fault parameter without its key in ScenarioFault: ") + key);
}

std::vector<drivers::FaultSpec> faults_of(const ScenarioFile& file,
                                          const model::ConfigOrigin& origin,
                                          const std::vector<VehicleConfig>& vehicles) {
  std::vector<drivers::FaultSpec> faults;
  for (std::size_t i = 0; i < file.faults.size(); ++i) {
    const ScenarioFault& f = file.faults[i];
    const std::string entry = "faults[" + std::to_string(i) + "]";
    auto fail = [&](const std::string& key, const std::string& problem) {
      throw model::ConfigFileError(origin.file, origin.line(entry + "." + key), entry + "." + key,
                                   problem);
    };
    const std::string kind = drivers::fault_kind_name(f.kind);
    FaultRequest r;
    r.vehicle = f.vehicle;
    r.kind = f.kind;
    r.device = f.device;
    r.field = f.field;
    r.element = f.element;
    r.fin = f.fin;
    r.start_ns = std::llround(f.t * 1e9);
    r.end_ns = f.duration ? std::llround((f.t + *f.duration) * 1e9) : -1;
    // The file stores SI already (its Field scale): no parameter scale here.
    for (const drivers::FaultParameter& p : drivers::fault_parameters()) {
      const std::optional<double>& given = parameter(f, p.key);
      if (p.kind != f.kind) {
        if (given)
          fail(p.key, "is not a parameter of " + kind);
        continue;
      }
      if (!given && !p.optional)
        fail("kind", kind + " needs " + p.key);
      if (!given)
        continue;
      if (p.is_rate) {
        r.rate = *given;
      } else {
        r.has_value = true;
        r.value = *given;
      }
    }
    drivers::FaultSpec spec;
    spec.id = static_cast<std::uint32_t>(i);
    if (const FaultRequestProblem problem = resolve_fault(r, vehicles, spec))
      fail(problem.key, problem.problem);
    faults.push_back(spec);
  }
  return faults;
}

Scenario from(const ScenarioFile& file, const model::ConfigOrigin& origin,
              const std::vector<VehicleConfig>& vehicles) {
  model::ConfigValidator::validate(file, origin);
  if (file.commands.empty() && file.faults.empty())
    throw model::ConfigFileError(origin.file, 1, "commands",
                                 "a scenario needs commands, faults or both");
  return Scenario(events_of(file, origin, vehicles), faults_of(file, origin, vehicles));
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
