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
//
// And faults (docs/faults.md), each from t for a duration (or to the end):
//
//   faults:
//     - {t: 10, duration: 5, vehicle: lauv_1, kind: stuck, device: depth}
//     - {t: 12, vehicle: lauv_1, kind: bias, device: imu, field: heading, bias: 0.1}
//     - {t: 20, duration: 10, vehicle: lauv_1, kind: fin_stuck, fin: 1, angle_deg: 5}
//
// A fault's start and end are taken at the first tick boundary at or after
// them; a fault shorter than one tick is refused.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/drivers/actuator_command_event.hpp"
#include "lauv/drivers/fault.hpp"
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

/// One fault of the file, as written (its parameters by name: each kind
/// takes the ones docs/faults.md lists, and no other).
struct ScenarioFault {
  double t = 0.0;                  // s of sim time
  std::optional<double> duration;  // s; absent: until the run ends
  std::string vehicle;
  drivers::FaultKind kind = lauv_msg_FAULT_STUCK;
  std::string device;  // sensor faults: a device of the catalogue
  std::string field;   // bias, drift, noise, spikes: one of the device's fields
  int element = -1;    // an element of an array field
  int fin = -1;        // fin faults: 0 top, 1 starboard, 2 bottom, 3 port
  std::optional<double> bias, drift, sigma, magnitude, spike_rate, delay;
  std::optional<double> angle, max_angle, max_rate;  // rad, rad/s (the file: degrees)
  std::optional<double> efficiency, rpm, leak_rate;
};

struct ScenarioFile {
  std::vector<ScenarioCommand> commands;
  std::vector<ScenarioFault> faults;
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
void serialize(A& a, ScenarioFault& f) {
  a.field("t", f.t,
          {.unit = "s",
           .range = model::between(0, 1e7),
           .required = true,
           .doc = "sim time it starts: the first tick boundary at or after it"});
  a.field(
      "duration", f.duration,
      {.unit = "s", .range = model::above_up_to(0, 1e7), .doc = "how long; absent: to the end"});
  a.field("vehicle", f.vehicle, {.required = true, .doc = "a vehicle of the configuration"});
  a.choice("kind", f.kind, LAUV_FAULT_KIND_NAMES, {.required = true, .doc = "what goes wrong"});
  a.field("device", f.device, {.doc = "sensor faults: the device (imu, depth, gps, ...)"});
  a.field("field", f.field, {.doc = "bias, drift, noise, spikes: the field (default: the first)"});
  a.field("element", f.element,
          {.range = model::between(-1, 15), .doc = "an element of an array field; -1: all"});
  a.field("fin", f.fin, {.range = model::between(-1, 3), .doc = "fin faults: the fin, 0..3"});
  a.field("bias", f.bias, {.doc = "bias: added to the field, in its unit"});
  a.field("drift", f.drift, {.doc = "drift: added per second since the start, field unit/s"});
  a.field("sigma", f.sigma, {.range = model::above(0), .doc = "noise: σ, in the field's unit"});
  a.field("magnitude", f.magnitude,
          {.range = model::above(0), .doc = "spikes: ± this on an outlier, field unit"});
  a.field(
      "spike_rate", f.spike_rate,
      {.unit = "Hz", .range = model::above_up_to(0, 1e4), .doc = "spikes: outliers per second"});
  a.field("delay", f.delay,
          {.unit = "s", .range = model::above_up_to(0, 60), .doc = "delay: extra latency"});
  a.field("angle_deg", f.angle,
          {.unit = "deg",
           .scale = model::kDegree,
           .doc = "fin_stuck: the angle it holds (default: where it is)"});
  a.field("max_angle_deg", f.max_angle,
          {.unit = "deg",
           .range = model::at_least(0),
           .scale = model::kDegree,
           .doc = "fin_range: the range left, ±"});
  a.field("max_rate_deg_s", f.max_rate,
          {.unit = "deg/s",
           .range = model::above(0),
           .scale = model::kDegree,
           .doc = "fin_slow: the rate left"});
  a.field("efficiency", f.efficiency,
          {.range = model::between(0, 1), .doc = "thruster_efficiency: thrust × this"});
  a.field("rpm", f.rpm, {.unit = "rpm", .doc = "thruster_stuck: the rpm held (default: its rpm)"});
  a.field("leak_rate", f.leak_rate,
          {.unit = "N/s", .range = model::above(0), .doc = "leak: buoyancy lost per second"});
}

template <class A>
void serialize(A& a, ScenarioFile& f) {
  a.sections("commands", f.commands, {.doc = "applied in time, then file order"});
  a.sections("faults", f.faults, {.doc = "fault injection (docs/faults.md)"});
}

class Scenario {
 public:
  Scenario() = default;
  explicit Scenario(std::vector<ActuatorCommandEvent> events,
                    std::vector<drivers::FaultSpec> faults = {});  // events sorted stably by time

  /// Throws model::ConfigFileError naming file, line and key.
  static Scenario load(const std::filesystem::path& path,
                       const std::vector<VehicleConfig>& vehicles);
  static Scenario parse(const std::string& yaml, const std::string& source,
                        const std::vector<VehicleConfig>& vehicles);

  const std::vector<ActuatorCommandEvent>& events() const { return events_; }
  /// The faults, in file order (their ids), checked against the vehicles.
  const std::vector<drivers::FaultSpec>& faults() const { return faults_; }

 private:
  std::vector<ActuatorCommandEvent> events_;
  std::vector<drivers::FaultSpec> faults_;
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
