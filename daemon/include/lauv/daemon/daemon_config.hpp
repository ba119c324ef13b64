// The daemon's configuration file (YAML): the vehicles and their initial
// states, the environment, the loop's timing and scheduling, the run mode, the
// seed, logging, telemetry, the DDS domain and the lock-step controllers.
// config/lauvsimd.yaml is the working default for one LAUV, with every key
// commented. Each section's keys are declared once, below (serialize(),
// model/config_field.hpp), with their units, defaults and ranges; the
// documentation's key table is made from them.
//
// Loading is read, then override, then validate: the command line replaces
// what it replaces and the one validation checks every rule, so a value
// from the file and one from the command line pass the same checks. Any
// problem is a model::ConfigFileError naming the file, the line and the key
// (or the command-line option), and the daemon exits 78 (EX_CONFIG; 64 for an
// option) without starting anything.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lauv/dds/domain.hpp"
#include "lauv/drivers/actuator_drivers.hpp"
#include "lauv/drivers/device_profile.hpp"
#include "lauv/drivers/geodetic.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/model/config_field.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "lauv/model/vehicle_params.hpp"
#include "lauv/model/world.hpp"
#include "lauv/platform/clock.hpp"
#include "lauv/platform/periodic_timer.hpp"
#include "lauv/platform/rt_thread.hpp"

namespace lauv::daemon {

enum class RunMode {
  kRealtime,  // paced by the wall clock at the period, SCHED_FIFO
  kFast,      // as fast as possible, or at `speed` times real time
  kLockstep,  // one tick each time a controller says so
};
const char* to_string(RunMode mode) noexcept;
/// "realtime", "fast" or "lockstep"; nullopt otherwise.
std::optional<RunMode> parse_run_mode(const std::string& text);

/// What to do when the system refuses SCHED_FIFO or mlockall.
enum class RealtimeRequirement {
  kRequired,  // refuse to start, exit 1
  kDegrade,   // say so loudly and run with what was granted
};

using drivers::GeodeticOrigin;

/// The vehicle's state at tick 0, as the file gives it.
struct InitialState {
  model::Vector3 position = model::Vector3::Zero();  // NED, of the CB, m
  model::Vector3 attitude = model::Vector3::Zero();  // roll, pitch, yaw, rad (file: deg)
  model::Vector6 velocity = model::Vector6::Zero();  // ν: u v w (m/s) p q r (rad/s)
  double rpm = 0.0;                                  // propeller
  /// The state at the CB (attitude as a quaternion).
  model::VehicleState state() const;
};

struct VehicleConfig {
  std::string name;                    // unique; the DDS topics carry it
  std::filesystem::path vehicle_file;  // resolved against the configuration's folder
  model::VehicleParams params;         // read from it
  std::filesystem::path devices_file;  // the device file; empty: no sensors simulated
  drivers::DeviceProfile devices;      // its sensor and actuator driver profiles
  GeodeticOrigin origin;
  InitialState initial;
};

struct LoopConfig {
  platform::Duration period = std::chrono::milliseconds(10);
  platform::SchedPolicy policy = platform::SchedPolicy::kFifo;
  int priority = 80;      // fifo and rr; SCHED_OTHER has none
  std::vector<int> cpus;  // empty: any
  platform::OverrunPolicy overrun = platform::OverrunPolicy::kSkipMissed;
  RealtimeRequirement realtime = RealtimeRequirement::kDegrade;
  bool lock_memory = true;
  std::size_t heap_reserve_bytes = 64u << 20;
  std::size_t stack_size = 1u << 20;
  /// The priority the loop thread asks for: 0 under SCHED_OTHER.
  int thread_priority() const noexcept {
    return policy == platform::SchedPolicy::kOther ? 0 : priority;
  }
};

/// The file's `world:` section (the rest of model::WorldConfig is derived:
/// the step is the loop period, the seed the master seed; world_config()).
struct WorldOptions {
  model::Integrator integrator = model::Integrator::kOde;
  bool seabed_collision = false;
  bool vehicle_collision = false;
};

enum class LogSink { kAuto, kConsole, kFile, kJournal };

struct LoggingConfig {
  std::string level = "info";     // trace, debug, info, warn, error
  LogSink sink = LogSink::kAuto;  // auto: the journal under systemd, else the console
  std::filesystem::path file;     // for LogSink::kFile
};

struct TelemetryConfig {
  platform::Duration period = std::chrono::seconds(1);
};

/// The DDS side: which domain and Cyclone profile, and the rates of the
/// simulator's own topics (device rates are in each vehicle's device file).
struct DdsConfig {
  bool enabled = true;
  std::uint32_t domain = dds::kDefaultDomain;
  std::filesystem::path profile;  // Cyclone XML; empty: built-in loopback (lo, no multicast)
  double truth_rate_hz = 10.0;    // ground truth, per vehicle (whole ticks)
  double clock_rate_hz = 10.0;    // sim clock outside lock-step (every tick in lock-step)
  bool ros2 = false;              // also the ROS 2 form of the streams (docs/ros2.md)
  dds::SecurityFiles security;    // DDS Security (docs/security.md); none named: off
  /// Before publishing, how long to look for another simulator on the domain.
  platform::Duration discovery_wait = std::chrono::seconds(1);
  bool refuse_other_publishers = true;  // found one: exit 75 (false: warn and run)
};

/// Lock-step mode: the controllers that must acknowledge every tick.
struct LockstepConfig {
  std::vector<std::string> controllers;                         // names in their acknowledgements
  platform::Duration tick_timeout = std::chrono::seconds(10);   // per tick
  platform::Duration start_timeout = std::chrono::seconds(60);  // for tick 0 (controllers start)
};

struct DaemonConfig {
  std::string source;  // the file it came from
  RunMode mode = RunMode::kRealtime;
  double speed = 0.0;     // fast mode: 0 = as fast as possible, else × real time
  double duration = 0.0;  // s of sim time; 0 = until stopped
  std::uint64_t seed = 1;
  std::filesystem::path scenario;  // empty: none
  LoopConfig loop;
  WorldOptions world;
  model::EnvironmentParams environment;
  std::vector<VehicleConfig> vehicles;
  LoggingConfig logging;
  TelemetryConfig telemetry;
  DdsConfig dds;
  LockstepConfig lockstep;
};

/// The world of the configuration: its options and environment, the loop
/// period as the step and the master seed.
model::WorldConfig world_config(const DaemonConfig& c);
/// The vehicle called `name`, nullptr if there is none (its index: the
/// pointer less vehicles.data()).
const VehicleConfig* find_vehicle(const std::vector<VehicleConfig>& vehicles,
                                  std::string_view name) noexcept;
/// One vehicle's actuator drivers, from its device file, at the loop period.
drivers::ActuatorDriverConfig actuator_config(const VehicleConfig& v, platform::Duration period);

/// Reads the file (and every vehicle and device file it names) without
/// validating it: for a caller that replaces values (the command line) and
/// then calls validate(). Throws model::ConfigFileError.
DaemonConfig read_daemon_config(const std::filesystem::path& path, model::ConfigOrigin& origin);
/// The one check of every rule (each vehicle and device file's too).
/// Throws model::ConfigFileError (model::VehicleFileError for a vehicle file).
void validate(const DaemonConfig& config, const model::ConfigOrigin& origin);

/// Reads and validates the file. Throws model::ConfigFileError.
DaemonConfig load_daemon_config(const std::filesystem::path& path);
/// The same from text in memory; relative paths resolve against `base_dir`.
DaemonConfig parse_daemon_config(const std::string& yaml, const std::string& source,
                                 const std::filesystem::path& base_dir);

// ---------------------------------------------------------------------------
// The declaration.

/// "" if vehicles[i] has a name no earlier vehicle has.
std::string duplicate_vehicle_problem(const std::vector<VehicleConfig>& v, std::size_t i);
/// "" if the controller names are 1..31 characters and distinct.
std::string controllers_problem(const std::vector<std::string>& names);

template <class A>
void serialize(A& a, InitialState& s, const model::VehicleParams& params) {
  using model::between;
  a.field("position", s.position,
          {.unit = "m", .range = between(-1e6, 1e6), .doc = "NED position of the CB"});
  a.field("attitude_deg", s.attitude,
          {.unit = "deg", .scale = model::kDegree, .doc = "roll, pitch, yaw"});
  a.field("velocity", s.velocity,
          {.unit = "m/s, rad/s", .range = between(-20, 20), .doc = "ν: u v w p q r"});
  a.field("rpm", s.rpm, {.unit = "rpm", .doc = "propeller; within the vehicle's max_rpm"});
  a.rule("rpm", [&](const auto&) -> std::string {
    return std::abs(s.rpm) <= params.thruster.max_rpm ? "" : "exceeds the vehicle's max_rpm";
  });
}

template <class A>
void serialize(A& a, VehicleConfig& v) {
  a.field("name", v.name,
          {.required = true, .doc = "letters, digits and _: it names the vehicle's DDS topics"});
  a.rule("name", [&](const auto&) { return drivers::vehicle_name_problem(v.name); });
  a.file("vehicle_file", v.vehicle_file, v.params, model::kVehicleFile,
         {.required = true, .what = "vehicle file", .doc = "the vehicle's parameters"});
  a.file("devices", v.devices_file, v.devices, drivers::kDeviceFile,
         {.what = "device file", .doc = "its sensors and actuator drivers; absent: no sensors"});
  a.section("origin", v.origin, {.doc = "WGS-84 position of this vehicle's NED origin"});
  a.group("initial", [&](auto& i) { serialize(i, v.initial, v.params); });
}

template <class A>
void serialize(A& a, LoopConfig& c) {
  using platform::OverrunPolicy;
  using platform::SchedPolicy;
  a.field("period_ms", c.period,
          {.unit = "ms",
           .range = model::between(0.1, 1000),
           .scale = 1e-3,
           .doc = "tick period (10: the paper's 0.01 s step)"});
  a.choice("policy", c.policy,
           {{"fifo", SchedPolicy::kFifo},
            {"rr", SchedPolicy::kRoundRobin},
            {"other", SchedPolicy::kOther}},
           {.doc = "scheduling of the loop thread"});
  a.field("priority", c.priority, {.doc = "1..99 for fifo and rr; 0 (or absent) for other"});
  a.rule("priority", [&, given = a.given("priority")](const auto&) -> std::string {
    if (c.policy == SchedPolicy::kOther)
      return !given || c.priority == 0
                 ? ""
                 : "must be 0 with policy 'other' (SCHED_OTHER has no priorities)";
    return c.priority >= 1 && c.priority <= 99 ? "" : "must be 1..99 for SCHED_FIFO/SCHED_RR";
  });
  a.field("cpus", c.cpus,
          {.range = model::between(0, 1023), .doc = "pin the loop to these CPUs; empty: any"});
  a.choice("overrun", c.overrun,
           {{"skip", OverrunPolicy::kSkipMissed}, {"catch_up", OverrunPolicy::kCatchUp}},
           {.doc = "skip: drop missed periods and keep phase; catch_up: run them late"});
  a.choice(
      "realtime", c.realtime,
      {{"required", RealtimeRequirement::kRequired}, {"degrade", RealtimeRequirement::kDegrade}},
      {.doc = "without SCHED_FIFO and locked memory: refuse to start, or run and say so"});
  a.field("lock_memory", c.lock_memory, {.doc = "mlockall(MCL_CURRENT | MCL_FUTURE)"});
  a.field("heap_reserve_mb", c.heap_reserve_bytes,
          {.unit = "MiB",
           .range = model::between(0, 4096),
           .scale = 1048576.0,
           .doc = "heap prefaulted at start so later allocations do not fault"});
  a.field("stack_kb", c.stack_size,
          {.unit = "KiB",
           .range = model::between(256, 65536),
           .scale = 1024.0,
           .doc = "loop thread stack, prefaulted"});
}

template <class A>
void serialize(A& a, WorldOptions& w) {
  a.choice("integrator", w.integrator,
           {{"ode", model::Integrator::kOde}, {"rk4", model::Integrator::kRk4}},
           {.doc = "ode: dWorldStep (the paper's Euler step); rk4: the reference, no contacts"});
  a.field("seabed_collision", w.seabed_collision, {.doc = "ODE contacts with the seabed"});
  a.field("vehicle_collision", w.vehicle_collision, {.doc = "ODE contacts between vehicles"});
  a.rule("integrator", [&](const auto&) -> std::string {
    return w.integrator == model::Integrator::kRk4 && (w.seabed_collision || w.vehicle_collision)
               ? "collisions need the ode integrator (rk4 has no contacts)"
               : "";
  });
}

template <class A>
void serialize(A& a, LoggingConfig& l) {
  a.choice("level", l.level,
           {{"trace", std::string("trace")},
            {"debug", std::string("debug")},
            {"info", std::string("info")},
            {"warn", std::string("warn")},
            {"error", std::string("error")}},
           {});
  a.choice("sink", l.sink,
           {{"auto", LogSink::kAuto},
            {"console", LogSink::kConsole},
            {"file", LogSink::kFile},
            {"journal", LogSink::kJournal}},
           {.doc = "auto: the journal under systemd, else the console"});
  a.field("file", l.file, {.doc = "for sink: file"});
  a.rule("sink", [&](const auto&) -> std::string {
    return l.sink == LogSink::kFile && l.file.empty() ? "sink 'file' needs a 'file'" : "";
  });
}

template <class A>
void serialize(A& a, TelemetryConfig& t) {
  a.field("period_s", t.period,
          {.unit = "s",
           .range = model::between(0.1, 3600),
           .doc = "how often the latency and load figures are logged, sent and published"});
}

template <class A>
void serialize(A& a, DdsConfig& d) {
  a.field("enabled", d.enabled, {.doc = "false: no DDS at all (scenario-only runs)"});
  a.field("domain", d.domain,
          {.range = model::between(0, dds::kMaxDomainId),
           .why = "Cyclone's default port mapping ends there",
           .doc = "the controller must use the same"});
  a.field("profile", d.profile,
          {.must_exist = true,
           .what = "Cyclone DDS profile",
           .doc = "Cyclone XML; none: the built-in loopback profile"});
  a.field("truth_rate_hz", d.truth_rate_hz,
          {.unit = "Hz", .whole_ticks = true, .doc = "ground truth per vehicle"});
  a.field("clock_rate_hz", d.clock_rate_hz,
          {.unit = "Hz", .whole_ticks = true, .doc = "lauvsim/clock outside lock-step"});
  a.field("ros2", d.ros2,
          {.doc = "true: also publish and subscribe the ROS 2 topics (docs/ros2.md)"});
  a.field(
      "discovery_wait_s", d.discovery_wait,
      {.unit = "s",
       .range = model::between(0, 60),
       .doc = "before publishing: how long to look for another simulator writing these topics"});
  a.field("refuse_other_publishers", d.refuse_other_publishers,
          {.doc = "another simulator found: refuse to start (exit 75); false: warn and run"});
  a.section("security", d.security,
            {.doc = "DDS Security: the identity and permissions files (docs/security.md); none: "
                    "off"});
}

template <class A>
void serialize(A& a, LockstepConfig& l) {
  a.field("controllers", l.controllers,
          {.doc = "the names the controllers put in their acknowledgements"});
  a.rule("controllers", [&](const auto&) { return controllers_problem(l.controllers); });
  a.field("tick_timeout_s", l.tick_timeout,
          {.unit = "s",
           .range = model::above_up_to(0, 3600),
           .doc = "a controller this late for a tick stops the run, naming it"});
  a.field("start_timeout_s", l.start_timeout,
          {.unit = "s",
           .range = model::above_up_to(0, 86400),
           .doc = "for tick 0: time for the controllers to start"});
}

template <class A>
void serialize(A& a, DaemonConfig& c) {
  a.choice("mode", c.mode,
           {{"realtime", RunMode::kRealtime},
            {"fast", RunMode::kFast},
            {"lockstep", RunMode::kLockstep}},
           {.doc = "the command line's --mode overrides"});
  a.field(
      "speed", c.speed,
      {.range = model::at_least(0), .doc = "fast mode: times real time; 0: as fast as possible"});
  a.field("duration", c.duration,
          {.unit = "s", .range = model::between(0, 1e9), .doc = "sim time; 0: until stopped"});
  a.field("seed", c.seed, {.doc = "master seed: every random stream derives from it"});
  a.field("scenario", c.scenario, {.doc = "timed actuator commands (none by default)"});
  a.section("loop", c.loop);
  a.section("world", c.world);
  a.section("environment", c.environment);
  // The device files' rates are checked against this configuration's tick.
  a.sections("vehicles", c.vehicles, {.required = true, .min_items = 1});
  for (std::size_t i = 1; i < c.vehicles.size(); ++i) {
    const std::string key = "vehicles[" + std::to_string(i) + "].name";
    a.rule(key.c_str(), [&c, i](const auto&) { return duplicate_vehicle_problem(c.vehicles, i); });
  }
  a.section("logging", c.logging);
  a.section("telemetry", c.telemetry);
  a.section("dds", c.dds, {.doc = "the simulated drivers' topics (docs/topics.md)"});
  a.section("lockstep", c.lockstep,
            {.doc = "mode lockstep: advance only when every controller acknowledged the tick"});
  a.rule("lockstep", [&](const auto&) -> std::string {
    return c.mode == RunMode::kLockstep && c.lockstep.controllers.empty() && c.dds.enabled
               ? "mode lockstep needs lockstep.controllers: the controllers that acknowledge "
                 "each tick"
               : "";
  });
}

}  // namespace lauv::daemon
