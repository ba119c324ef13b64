// Scenario files: timed actuator commands in sim time (thruster command and
// the four fin angles per vehicle), for runs without a controller:
//
//   commands:
//     - {t: 0.0, vehicle: lauv_1, thruster: 0.77}
//     - {t: 5.0, vehicle: lauv_1, fins_deg: [0, 5, 0, 5]}
//
// Each entry gives a thruster command in [-1, 1], fin angles (fins in rad or
// fins_deg in degrees, within the vehicle's servo limit), or both. Entries are
// applied in time order, entries of the same time in file order.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/drivers/actuator_command_event.hpp"
#include "lauv/model/config_field.hpp"

namespace lauv::daemon {

using drivers::ActuatorCommandEvent;

/// One entry of the file, as written.
struct ScenarioCommand {
  double t = 0.0;  // s of sim time
  std::string vehicle;
  std::optional<double> thruster;  // [-1, 1]
  std::vector<double> fins;        // rad (the file: fins in rad or fins_deg in degrees)
};

struct ScenarioFile {
  std::vector<ScenarioCommand> commands;
};

template <class A>
void serialize(A& a, ScenarioCommand& c) {
  a.field("t", c.t,
          {.unit = "s",
           .range = model::between(0, 1e7),
           .required = true,
           .doc = "sim time: applied at the first tick boundary at or after it"});
  a.field("vehicle", c.vehicle, {.required = true, .doc = "a vehicle of the configuration"});
  a.field("thruster", c.thruster, {.range = model::between(-1, 1), .doc = "thruster command"});
  a.field("fins", c.fins, {.unit = "rad", .either = "fins_deg", .items = 4, .doc = "fins 0..3"});
  a.field("fins_deg", c.fins,
          {.unit = "deg",
           .scale = model::kDegree,
           .either = "fins",
           .items = 4,
           .doc = "the same in degrees"});
  a.rule("t", [&](const auto&) -> std::string {
    return c.thruster || !c.fins.empty() ? "" : "a command needs thruster, fins or fins_deg";
  });
}

template <class A>
void serialize(A& a, ScenarioFile& f) {
  a.sections("commands", f.commands, {.required = true, .doc = "applied in time, then file order"});
}

class Scenario {
 public:
  Scenario() = default;
  explicit Scenario(std::vector<ActuatorCommandEvent> events);  // sorted stably by time

  /// Throws model::ConfigFileError naming file, line and key.
  static Scenario load(const std::filesystem::path& path,
                       const std::vector<VehicleConfig>& vehicles);
  static Scenario parse(const std::string& yaml, const std::string& source,
                        const std::vector<VehicleConfig>& vehicles);

  const std::vector<ActuatorCommandEvent>& events() const { return events_; }

 private:
  std::vector<ActuatorCommandEvent> events_;
};

/// Hands out a scenario's events as sim time passes; no allocation.
class ScenarioPlayer {
 public:
  explicit ScenarioPlayer(const Scenario& scenario) : events_(scenario.events()) {}
  /// The events due at or before `sim_time_ns` not handed out yet, in order.
  std::span<const ActuatorCommandEvent> due(std::int64_t sim_time_ns);

 private:
  const std::vector<ActuatorCommandEvent>& events_;
  std::size_t next_ = 0;
};

}  // namespace lauv::daemon
