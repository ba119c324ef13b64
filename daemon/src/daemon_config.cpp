#include "lauv/daemon/daemon_config.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "lauv/model/vehicle_file.hpp"

namespace lauv::daemon {
namespace {

using model::YamlSection;
constexpr double kDegToRad = M_PI / 180.0;

platform::Duration seconds_to_duration(double s) {
  return platform::Duration{static_cast<std::int64_t>(std::llround(s * 1e9))};
}

LoopConfig parse_loop(const YamlSection& s) {
  LoopConfig c;
  const double period_ms = s.number_or("period_ms", 10.0);
  if (!(period_ms >= 0.1 && period_ms <= 1000.0)) {
    s.fail("period_ms", "must be between 0.1 and 1000 ms");
  }
  c.period = seconds_to_duration(period_ms * 1e-3);
  const std::string policy = s.choice_or("policy", {"fifo", "rr", "other"}, "fifo");
  c.policy = policy == "fifo" ? platform::SchedPolicy::kFifo
             : policy == "rr" ? platform::SchedPolicy::kRoundRobin
                              : platform::SchedPolicy::kOther;
  c.priority = static_cast<int>(
      s.integer_or("priority", c.policy == platform::SchedPolicy::kOther ? 0 : 80));
  if (c.policy == platform::SchedPolicy::kOther && c.priority != 0) {
    s.fail("priority", "must be 0 with policy 'other' (SCHED_OTHER has no priorities)");
  }
  if (c.policy != platform::SchedPolicy::kOther && (c.priority < 1 || c.priority > 99)) {
    s.fail("priority", "must be 1..99 for SCHED_FIFO/SCHED_RR");
  }
  if (s.has("cpus")) {
    for (double cpu : s.number_list("cpus")) {
      if (cpu < 0 || cpu != std::floor(cpu) || cpu > 1023)
        s.fail("cpus", "CPU numbers are 0..1023");
      c.cpus.push_back(static_cast<int>(cpu));
    }
  }
  c.overrun = s.choice_or("overrun", {"skip", "catch_up"}, "skip") == "skip"
                  ? platform::OverrunPolicy::kSkipMissed
                  : platform::OverrunPolicy::kCatchUp;
  c.realtime = s.choice_or("realtime", {"required", "degrade"}, "degrade") == "required"
                   ? RealtimeRequirement::kRequired
                   : RealtimeRequirement::kDegrade;
  c.lock_memory = s.boolean_or("lock_memory", true);
  const std::int64_t reserve_mb = s.integer_or("heap_reserve_mb", 64);
  if (reserve_mb < 0 || reserve_mb > 4096)
    s.fail("heap_reserve_mb", "must be 0..4096 MiB");
  c.heap_reserve_bytes = static_cast<std::size_t>(reserve_mb) << 20;
  const std::int64_t stack_kb = s.integer_or("stack_kb", 1024);
  if (stack_kb < 256 || stack_kb > 65536)
    s.fail("stack_kb", "must be 256..65536 KiB");
  c.stack_size = static_cast<std::size_t>(stack_kb) << 10;
  return c;
}

model::EnvironmentParams parse_environment(const YamlSection& s) {
  model::EnvironmentParams e;
  if (s.has("current")) {
    const YamlSection c = s.section("current", {}, {"mean_ned", "sigma", "time_constant"});
    if (c.has("mean_ned")) {
      e.current.mean_ned = c.vector3("mean_ned");
      if (e.current.mean_ned.norm() > 10)
        c.fail("mean_ned", "must be under 10 m/s");
    }
    e.current.sigma = c.number_or("sigma", 0.0);
    if (e.current.sigma < 0 || e.current.sigma > 5)
      c.fail("sigma", "must be 0..5 m/s");
    e.current.time_constant = c.number_or("time_constant", 300.0);
    if (!(e.current.time_constant > 0))
      c.fail("time_constant", "must be > 0 s");
  }
  e.seabed_depth = s.number_or_infinity("seabed_depth", e.seabed_depth);
  if (!(e.seabed_depth > 0))
    s.fail("seabed_depth", "must be > 0 m (or .inf for no seabed)");
  return e;
}

drivers::ActuatorDriverConfig actuator_config(const drivers::ActuatorProfile& a,
                                              platform::Duration period) {
  const auto ticks = [&](double rate_hz) { return ticks_per_sample(rate_hz, period); };
  drivers::ActuatorDriverConfig c;
  c.thruster_timeout = a.command_timeout;
  c.fin_timeout = a.command_timeout;
  c.thruster_feedback_ticks = ticks(a.thruster_feedback_rate_hz);
  c.fin_feedback_ticks = ticks(a.fin_feedback_rate_hz);
  return c;
}

VehicleConfig parse_vehicle(const YamlSection& s, const std::filesystem::path& base_dir,
                            platform::Duration period) {
  VehicleConfig v;
  v.name = s.text("name");
  // It prefixes the vehicle's DDS topic names, where Cyclone allows letters,
  // digits and '_' (no '-'), and fills the 31 characters of the sample header.
  if (v.name.empty() || v.name.size() > 31 ||
      !std::isalpha(static_cast<unsigned char>(v.name[0])) ||
      v.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
          std::string::npos) {
    s.fail("name",
           "must be 1..31 letters, digits and '_', starting with a letter (it names DDS topics)");
  }
  std::filesystem::path file = s.text("vehicle_file");
  v.vehicle_file = file.is_absolute() ? file : base_dir / file;
  try {
    v.params = model::load_vehicle_file(v.vehicle_file);
  } catch (const model::VehicleFileError& e) {
    // A file that could not be read at all (no line, no key) is a mistake in
    // this configuration: point at the entry that names it. A bad vehicle
    // file keeps its own file, line and key.
    if (e.line() != 0 || !e.key().empty())
      throw;
    s.fail("vehicle_file", e.what());
  }
  if (s.has("devices") && !s.text("devices").empty()) {
    const std::filesystem::path d = s.text("devices");
    v.devices_file = d.is_absolute() ? d : base_dir / d;
    if (!std::filesystem::is_regular_file(v.devices_file))
      s.fail("devices", "cannot read the device file '" + v.devices_file.string() + "'");
    v.devices = drivers::load_device_profile(v.devices_file, period);  // its own file:line
  }
  v.actuators = actuator_config(v.devices.actuators, period);
  if (s.has("origin")) {
    const YamlSection o = s.section("origin", {"latitude_deg", "longitude_deg"}, {"altitude_m"});
    v.origin.latitude_deg = o.number("latitude_deg");
    v.origin.longitude_deg = o.number("longitude_deg");
    v.origin.altitude_m = o.number_or("altitude_m", 0.0);
    if (std::abs(v.origin.latitude_deg) > 90)
      o.fail("latitude_deg", "must be within ±90°");
    if (std::abs(v.origin.longitude_deg) > 180)
      o.fail("longitude_deg", "must be within ±180°");
  }
  model::Vector6 eta = model::Vector6::Zero(), nu = model::Vector6::Zero();
  if (s.has("initial")) {
    const YamlSection i = s.section("initial", {}, {"position", "attitude_deg", "velocity", "rpm"});
    if (i.has("position")) {
      eta.head<3>() = i.vector3("position");
      if (eta.head<3>().cwiseAbs().maxCoeff() > 1e6)
        i.fail("position", "must be within ±1e6 m");
    }
    if (i.has("attitude_deg"))
      eta.tail<3>() = i.vector3("attitude_deg") * kDegToRad;
    if (i.has("velocity")) {
      const std::vector<double> vel = i.numbers("velocity", 6);
      for (int k = 0; k < 6; ++k)
        nu(k) = vel[static_cast<std::size_t>(k)];
      if (nu.head<3>().cwiseAbs().maxCoeff() > 20 || nu.tail<3>().cwiseAbs().maxCoeff() > 20)
        i.fail("velocity", "must be within ±20 m/s and ±20 rad/s");
    }
    v.initial_rpm = i.number_or("rpm", 0.0);
    if (std::abs(v.initial_rpm) > v.params.thruster.max_rpm) {
      i.fail("rpm", "exceeds the vehicle's max_rpm");
    }
  }
  v.initial = model::state_from_eta(eta, nu);
  return v;
}

// A rate that is a whole number of ticks (samples are taken on ticks).
void check_tick_rate(const YamlSection& s, const char* key, double rate_hz,
                     platform::Duration period) {
  const double tick_hz = 1e9 / static_cast<double>(period.count());
  const double ticks = tick_hz / rate_hz;
  if (!(rate_hz > 0) || rate_hz > tick_hz || std::abs(ticks - std::round(ticks)) > 1e-9 * ticks) {
    s.fail(key, "must divide the tick rate (" + std::to_string(tick_hz) +
                    " Hz) into a whole number of ticks");
  }
}

DdsConfig parse_dds(const YamlSection& d, const std::filesystem::path& base_dir,
                    platform::Duration period) {
  DdsConfig c;
  c.enabled = d.boolean_or("enabled", true);
  const std::int64_t domain = d.integer_or("domain", c.domain);
  if (domain < 0 || domain > 232)  // the RTPS port mapping allows 0..232
    d.fail("domain", "must be 0..232");
  c.domain = static_cast<std::uint32_t>(domain);
  if (d.has("profile") && !d.text("profile").empty()) {
    const std::filesystem::path p = d.text("profile");
    c.profile = p.is_absolute() ? p : base_dir / p;
    if (!std::filesystem::is_regular_file(c.profile))
      d.fail("profile", "cannot read the Cyclone DDS profile '" + c.profile.string() + "'");
  }
  c.truth_rate_hz = d.number_or("truth_rate_hz", c.truth_rate_hz);
  check_tick_rate(d, "truth_rate_hz", c.truth_rate_hz, period);
  c.clock_rate_hz = d.number_or("clock_rate_hz", c.clock_rate_hz);
  check_tick_rate(d, "clock_rate_hz", c.clock_rate_hz, period);
  return c;
}

LockstepConfig parse_lockstep(const YamlSection& l) {
  LockstepConfig c;
  if (l.has("controllers")) {
    c.controllers = l.texts("controllers");
    std::set<std::string> seen;
    for (const std::string& name : c.controllers) {
      if (name.empty() || name.size() > 31)
        l.fail("controllers", "each name must be 1..31 characters");
      if (!seen.insert(name).second)
        l.fail("controllers", "duplicate controller '" + name + "'");
    }
  }
  const double tick = l.number_or("tick_timeout_s", 10.0);
  if (!(tick > 0 && tick <= 3600))
    l.fail("tick_timeout_s", "must be > 0 and <= 3600 s");
  c.tick_timeout = seconds_to_duration(tick);
  const double start = l.number_or("start_timeout_s", 60.0);
  if (!(start > 0 && start <= 86400))
    l.fail("start_timeout_s", "must be > 0 and <= 86400 s");
  c.start_timeout = seconds_to_duration(start);
  return c;
}

}  // namespace

std::int64_t ticks_per_sample(double rate_hz, platform::Duration period) noexcept {
  return std::max<std::int64_t>(
      1, std::llround(1e9 / (rate_hz * static_cast<double>(period.count()))));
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

DaemonConfig parse_daemon_config(const std::string& yaml, const std::string& source,
                                 const std::filesystem::path& base_dir) {
  const YamlSection top =
      YamlSection::parse(yaml, source, {"vehicles"},
                         {"mode", "speed", "duration", "seed", "scenario", "loop", "world",
                          "environment", "logging", "telemetry", "dds", "lockstep"});
  DaemonConfig c;
  c.source = source;
  c.mode = *parse_run_mode(top.choice_or("mode", {"realtime", "fast", "lockstep"}, "realtime"));
  c.speed = top.number_or("speed", 0.0);
  if (c.speed < 0)
    top.fail("speed", "must be >= 0 (0: as fast as possible)");
  c.duration = top.number_or("duration", 0.0);
  if (c.duration < 0 || c.duration > 1e9)
    top.fail("duration", "must be 0..1e9 s (0: until stopped)");
  const std::int64_t seed = top.integer_or("seed", 1);
  if (seed < 0)
    top.fail("seed", "must be >= 0");
  c.seed = static_cast<std::uint64_t>(seed);
  if (top.has("scenario") && !top.text("scenario").empty()) {
    const std::filesystem::path p = top.text("scenario");
    c.scenario = p.is_absolute() ? p : base_dir / p;
  }
  if (top.has("loop")) {
    c.loop = parse_loop(top.section("loop", {},
                                    {"period_ms", "policy", "priority", "cpus", "overrun",
                                     "realtime", "lock_memory", "heap_reserve_mb", "stack_kb"}));
  }
  c.world.step = static_cast<double>(c.loop.period.count()) * 1e-9;
  c.world.seed = c.seed;
  if (top.has("world")) {
    const YamlSection w =
        top.section("world", {}, {"integrator", "seabed_collision", "vehicle_collision"});
    c.world.integrator = w.choice_or("integrator", {"ode", "rk4"}, "ode") == "ode"
                             ? model::Integrator::kOde
                             : model::Integrator::kRk4;
    c.world.seabed_collision = w.boolean_or("seabed_collision", false);
    c.world.vehicle_collision = w.boolean_or("vehicle_collision", false);
    if (c.world.integrator == model::Integrator::kRk4 &&
        (c.world.seabed_collision || c.world.vehicle_collision)) {
      w.fail("integrator", "collisions need the ode integrator (rk4 has no contacts)");
    }
  }
  if (top.has("environment")) {
    c.world.environment =
        parse_environment(top.section("environment", {}, {"current", "seabed_depth"}));
  }
  std::set<std::string> names;
  for (const YamlSection& v :
       top.sections("vehicles", {"name", "vehicle_file"}, {"devices", "origin", "initial"})) {
    c.vehicles.push_back(parse_vehicle(v, base_dir, c.loop.period));
    if (!names.insert(c.vehicles.back().name).second) {
      v.fail("name", "duplicate vehicle name '" + c.vehicles.back().name + "'");
    }
  }
  if (top.has("logging")) {
    const YamlSection l = top.section("logging", {}, {"level", "sink", "file"});
    c.logging.level =
        l.choice_or("level", {"trace", "debug", "info", "warn", "error"}, c.logging.level);
    const std::string sink = l.choice_or("sink", {"auto", "console", "file", "journal"}, "auto");
    c.logging.sink = sink == "auto"      ? LogSink::kAuto
                     : sink == "console" ? LogSink::kConsole
                     : sink == "file"    ? LogSink::kFile
                                         : LogSink::kJournal;
    if (c.logging.sink == LogSink::kFile) {
      if (!l.has("file") || l.text("file").empty())
        l.fail("sink", "sink 'file' needs a 'file'");
      const std::filesystem::path f = l.text("file");
      c.logging.file = f.is_absolute() ? f : base_dir / f;
    }
  }
  if (top.has("telemetry")) {
    const YamlSection t = top.section("telemetry", {}, {"period_s"});
    const double period = t.number_or("period_s", 1.0);
    if (!(period >= 0.1 && period <= 3600))
      t.fail("period_s", "must be 0.1..3600 s");
    c.telemetry.period = seconds_to_duration(period);
  }
  if (top.has("dds")) {
    c.dds = parse_dds(
        top.section("dds", {}, {"enabled", "domain", "profile", "truth_rate_hz", "clock_rate_hz"}),
        base_dir, c.loop.period);
  }
  if (top.has("lockstep")) {
    c.lockstep = parse_lockstep(
        top.section("lockstep", {}, {"controllers", "tick_timeout_s", "start_timeout_s"}));
  }
  if (c.mode == RunMode::kLockstep && c.lockstep.controllers.empty() && c.dds.enabled)
    top.fail(
        "lockstep",
        "mode lockstep needs lockstep.controllers: the controllers that acknowledge each tick");
  return c;
}

DaemonConfig load_daemon_config(const std::filesystem::path& path) {
  const std::string text = model::read_config_file(path, "configuration file");
  return parse_daemon_config(text, path.string(), path.parent_path());
}

}  // namespace lauv::daemon
