#include "lauv/daemon/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "lauv/drivers/fault_targets.hpp"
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

// The file's keys for a fault's parameters, and which kind takes each: its
// value, or (spike_rate) its rate.
struct ParameterKey {
  const char* key;
  std::optional<double> ScenarioFault::*member;
  drivers::FaultKind kind;
  bool is_rate = false;
  bool optional = false;  // the kind has a default for it
};
constexpr ParameterKey kParameterKeys[] = {
    {"bias", &ScenarioFault::bias, lauv_msg_FAULT_BIAS},
    {"drift", &ScenarioFault::drift, lauv_msg_FAULT_DRIFT},
    {"sigma", &ScenarioFault::sigma, lauv_msg_FAULT_NOISE},
    {"magnitude", &ScenarioFault::magnitude, lauv_msg_FAULT_SPIKES},
    {"spike_rate", &ScenarioFault::spike_rate, lauv_msg_FAULT_SPIKES, true},
    {"delay", &ScenarioFault::delay, lauv_msg_FAULT_DELAY},
    {"angle_deg", &ScenarioFault::angle, lauv_msg_FAULT_FIN_STUCK, false, true},
    {"max_angle_deg", &ScenarioFault::max_angle, lauv_msg_FAULT_FIN_RANGE},
    {"max_rate_deg_s", &ScenarioFault::max_rate, lauv_msg_FAULT_FIN_SLOW},
    {"efficiency", &ScenarioFault::efficiency, lauv_msg_FAULT_THRUSTER_EFFICIENCY},
    {"rpm", &ScenarioFault::rpm, lauv_msg_FAULT_THRUSTER_STUCK, false, true},
    {"leak_rate", &ScenarioFault::leak_rate, lauv_msg_FAULT_LEAK},
};

std::string field_names(const drivers::FaultTargets& t) {
  std::string names;
  for (const drivers::FaultField& f : t.fields)
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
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
    const char* kind = drivers::fault_kind_name(f.kind);
    const auto it = std::find_if(vehicles.begin(), vehicles.end(),
                                 [&](const VehicleConfig& v) { return v.name == f.vehicle; });
    if (it == vehicles.end())
      fail("vehicle", "no vehicle named '" + f.vehicle + "' in the configuration");
    drivers::FaultSpec spec;
    spec.id = static_cast<std::uint32_t>(i);
    spec.vehicle = static_cast<int>(it - vehicles.begin());
    spec.kind = f.kind;
    spec.start_ns = std::llround(f.t * 1e9);
    spec.end_ns = f.duration ? std::llround((f.t + *f.duration) * 1e9) : -1;
    if (drivers::is_sensor_fault(f.kind)) {
      if (f.device.empty())
        fail("kind", std::string(kind) + " is a sensor fault: it needs a device");
      const drivers::FaultTargets* targets = drivers::fault_targets(f.device);
      if (targets == nullptr)
        fail("device", "no device named '" + f.device + "' in the catalogue");
      spec.stream = targets->stream;
      if (!it->devices.carries(spec.stream))
        fail("device", "vehicle '" + f.vehicle + "' carries no " + f.device +
                           " (its device file has no such section)");
      const bool per_field = f.kind == lauv_msg_FAULT_BIAS || f.kind == lauv_msg_FAULT_DRIFT ||
                             f.kind == lauv_msg_FAULT_NOISE || f.kind == lauv_msg_FAULT_SPIKES;
      if (!f.field.empty()) {
        if (!per_field)
          fail("field", std::string(kind) + " acts on the whole sample: it takes no field");
        spec.field = targets->field_index(f.field);
        if (spec.field < 0)
          fail("field",
               f.device + " has no field '" + f.field + "' (it has " + field_names(*targets) + ")");
      } else if (per_field) {
        spec.field = 0;
      }
      spec.element = f.element;
    } else if (!f.device.empty()) {
      fail("device", std::string(kind) + " is an actuator fault: it takes no device");
    } else if (!f.field.empty()) {
      fail("field", std::string(kind) + " is an actuator fault: it takes no field");
    }
    spec.fin = f.fin;
    for (const ParameterKey& p : kParameterKeys) {
      const std::optional<double>& given = f.*(p.member);
      if (p.kind != f.kind) {
        if (given)
          fail(p.key, std::string("is not a parameter of ") + kind);
        continue;
      }
      if (!given && !p.optional)
        fail("kind", std::string(kind) + " needs " + p.key);
      if (!given)
        continue;
      if (p.is_rate) {
        spec.rate = *given;
      } else {
        spec.has_value = true;
        spec.value = *given;
      }
    }
    const std::string problem = drivers::fault_problem(spec, it->params);
    if (!problem.empty())
      fail("kind", problem);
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
