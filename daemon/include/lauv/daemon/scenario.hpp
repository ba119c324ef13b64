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
#include <span>
#include <string>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/drivers/actuator_command_event.hpp"

namespace lauv::daemon {

using drivers::ActuatorCommandEvent;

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
