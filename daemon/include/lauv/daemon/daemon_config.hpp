// The daemon's configuration file (YAML): the vehicles and their initial
// states, the environment, the loop's timing and scheduling, the run mode, the
// seed, logging, telemetry, the DDS domain and the lock-step controllers. config/lauvsimd.yaml is
// the working default for one LAUV, with every key commented. Loading is all-or-nothing: any
// problem is a model::ConfigFileError naming the file, the line and the key, and the daemon exits
// 78 (EX_CONFIG) without starting anything.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lauv/dds/domain.hpp"
#include "lauv/drivers/actuator_drivers.hpp"
#include "lauv/drivers/device_profile.hpp"
#include "lauv/drivers/geodetic.hpp"
#include "lauv/model/vehicle_params.hpp"
#include "lauv/model/world.hpp"
#include "lauv/model/yaml_reader.hpp"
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

struct VehicleConfig {
  std::string name;                    // unique; the DDS topics carry it
  std::filesystem::path vehicle_file;  // resolved against the configuration's folder
  model::VehicleParams params;         // loaded and validated
  model::VehicleState initial;         // at the CB
  double initial_rpm = 0.0;
  GeodeticOrigin origin;
  std::filesystem::path devices_file;       // the device file; empty: no sensors simulated
  drivers::DeviceProfile devices;           // its sensor and actuator driver profiles
  drivers::ActuatorDriverConfig actuators;  // from devices.actuators: failsafe, feedback rates
};

struct LoopConfig {
  platform::Duration period = std::chrono::milliseconds(10);
  platform::SchedPolicy policy = platform::SchedPolicy::kFifo;
  int priority = 80;
  std::vector<int> cpus;  // empty: any
  platform::OverrunPolicy overrun = platform::OverrunPolicy::kSkipMissed;
  RealtimeRequirement realtime = RealtimeRequirement::kDegrade;
  bool lock_memory = true;
  std::size_t heap_reserve_bytes = 64u << 20;
  std::size_t stack_size = 1u << 20;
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
  double truth_rate_hz = 10.0;    // ground truth, per vehicle (must divide the tick rate)
  double clock_rate_hz = 10.0;    // sim clock outside lock-step (every tick in lock-step)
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
  LoopConfig loop;
  model::WorldConfig world;  // world.step is the loop period
  std::vector<VehicleConfig> vehicles;
  std::filesystem::path scenario;  // empty: none
  LoggingConfig logging;
  TelemetryConfig telemetry;
  DdsConfig dds;
  LockstepConfig lockstep;
};

/// Ticks between two samples of a stream at `rate_hz` (at least 1). The
/// loader has checked that the configured rates divide the tick rate.
std::int64_t ticks_per_sample(double rate_hz, platform::Duration period) noexcept;

/// Loads and validates the file (and every vehicle file it names). Throws
/// model::ConfigFileError (model::VehicleFileError for a bad vehicle file).
DaemonConfig load_daemon_config(const std::filesystem::path& path);

/// The same from text in memory; relative paths resolve against `base_dir`.
DaemonConfig parse_daemon_config(const std::string& yaml, const std::string& source,
                                 const std::filesystem::path& base_dir);

}  // namespace lauv::daemon
