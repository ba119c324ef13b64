#include "lauv/daemon/daemon.hpp"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "lauv/daemon/dds_interface.hpp"
#include "lauv/daemon/logging.hpp"
#include "lauv/daemon/loop_runner.hpp"
#include "lauv/daemon/realtime_setup.hpp"
#include "lauv/daemon/scenario.hpp"
#include "lauv/daemon/simulation.hpp"
#include "lauv/daemon/telemetry.hpp"
#include "lauv/daemon/trace_writer.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "lauv/platform/systemd_notify.hpp"
#include "lauv/recording/dds_recorder.hpp"

namespace lauv::daemon {
namespace {

using platform::Duration;
using platform::MonotonicClock;

constexpr std::size_t kSampleQueue = 1 << 16;
constexpr std::size_t kTruthQueue = 1 << 16;
constexpr std::size_t kCommandQueue = 1024;
constexpr std::size_t kOutgoingQueue = 1 << 15;
constexpr auto kSupervisorPeriod = std::chrono::milliseconds(20);

// Read, override, validate: the command line replaces values of the file
// and the one validation checks them all, naming the option for its own.
DaemonConfig load_configuration(const DaemonOptions& o, Scenario& scenario) {
  model::ConfigOrigin origin;
  DaemonConfig c = read_daemon_config(o.config, origin);
  if (o.mode) {
    c.mode = *o.mode;
    origin.override_key("mode", "--mode");
  }
  if (o.speed) {
    c.speed = *o.speed;
    origin.override_key("speed", "--speed");
  }
  if (o.duration) {
    c.duration = *o.duration;
    origin.override_key("duration", "--duration");
  }
  if (o.seed) {
    c.seed = *o.seed;
    origin.override_key("seed", "--seed");
  }
  if (o.scenario) {
    c.scenario = *o.scenario;
    origin.override_key("scenario", "--scenario");
  }
  if (o.domain) {
    c.dds.domain = *o.domain;
    origin.override_key("dds.domain", "--domain");
  }
  validate(c, origin);
  if (!o.record.empty() && !c.dds.enabled) {
    throw model::ConfigFileError(c.source, origin.line("dds.enabled"), "dds.enabled",
                                 "--record records DDS samples: DDS must be enabled");
  }
  if (!c.scenario.empty())
    scenario = Scenario::load(c.scenario, c.vehicles);
  return c;
}

std::int64_t max_ticks_of(const DaemonConfig& c) {
  if (c.duration <= 0)
    return 0;
  return std::llround(c.duration * 1e9 / static_cast<double>(c.loop.period.count()));
}

void log_loop_event(const LoopLogEvent& e, std::int64_t period_ns,
                    const std::vector<VehicleConfig>& vehicles) {
  const double t = static_cast<double>(e.a * period_ns) * 1e-9;
  switch (e.kind) {
    case LoopLogKind::kOverrun:
      spdlog::warn("tick {} (t={:.2f}s) overran: woke {:.0f} us late, {} deadline(s) missed", e.a,
                   t, static_cast<double>(e.c) * 1e-3, e.b);
      break;
    case LoopLogKind::kTraceDropped:
      spdlog::error("trace queue full at tick {}: {} ground-truth sample(s) dropped so far", e.a,
                    e.b);
      break;
    case LoopLogKind::kStalled:
      spdlog::warn("loop held at tick {} (SIGUSR2 fault injection): the watchdog will not be fed",
                   e.a);
      break;
    case LoopLogKind::kResumed:
      spdlog::warn("loop released at tick {}", e.a);
      break;
    case LoopLogKind::kFailsafe:
      spdlog::warn(
          "{}: actuator commands stopped at t={:.2f}s: failsafe engaged (thrust 0, fins "
          "neutral) until the next command",
          e.b >= 0 && static_cast<std::size_t>(e.b) < vehicles.size()
              ? vehicles[static_cast<std::size_t>(e.b)].name
              : std::to_string(e.b),
          t);
      break;
    case LoopLogKind::kSamplesDropped:
      spdlog::error("tick {}: the DDS publisher queue is full: {} driver sample(s) dropped so far",
                    e.a, e.b);
      break;
    case LoopLogKind::kNonFiniteState:
      spdlog::critical(
          "tick {} (t={:.2f}s) produced a non-finite vehicle state; stopped before running on "
          "NaN (check the initial state, the current and the vehicle file)",
          e.a, t);
      break;
  }
}

// Drains the loop's outputs on a non-real-time thread until the loop has
// finished and everything it produced is written.
class OutputPump {
 public:
  OutputPump(LoopLog& log, platform::SpscQueue<TruthSample>* truth, TraceWriter* trace,
             const LoopControl& control, const DaemonConfig& config)
      : log_(log),
        truth_(truth),
        trace_(trace),
        control_(control),
        period_ns_(config.loop.period.count()),
        vehicles_(config.vehicles) {}

  void run() {
    for (;;) {
      const bool finished = control_.finished.load(std::memory_order_acquire);
      const bool busy = drain();
      if (finished && !busy)
        break;
      // Idle: 20 ms holds at most 2 ticks of truth per vehicle in real time
      // (the queue takes 65536), and a log line 20 ms late is no loss. At
      // 2 ms this thread cost 1.2 % of a core in 475 wake-ups/s, measured.
      if (!busy)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (trace_) {
      try {
        trace_->flush();
      } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        failed_ = true;
      }
    }
  }
  bool failed() const { return failed_; }

 private:
  bool drain() {
    bool any = false;
    LoopLogEvent e;
    while (log_.pop(e)) {
      log_loop_event(e, period_ns_, vehicles_);
      any = true;
    }
    if (truth_) {
      TruthSample s;
      for (int i = 0; i < 4096 && truth_->try_pop(s); ++i) {
        trace_->write(s);
        any = true;
      }
      if (trace_->failed_rows() > 0 && !write_error_reported_) {
        spdlog::error("cannot write the trace: {} row(s) lost so far (disk full?)",
                      trace_->failed_rows());
        write_error_reported_ = true;
        failed_ = true;
      }
    }
    return any;
  }

  LoopLog& log_;
  platform::SpscQueue<TruthSample>* truth_;
  TraceWriter* trace_;
  const LoopControl& control_;
  std::int64_t period_ns_;
  const std::vector<VehicleConfig>& vehicles_;
  bool failed_ = false;
  bool write_error_reported_ = false;
};

nlohmann::json dds_json(const DdsInterface& dds, const Simulation& sim) {
  const PublisherStats& p = dds.publisher_stats();
  std::uint64_t written = 0;
  for (auto n : p.written)
    written += n;
  return {{"samples_written", written},
          {"write_errors", p.write_errors},
          {"max_backlog", p.max_backlog},
          {"samples_refused_by_queue", sim.samples_refused()},
          {"commands_accepted", dds.commands_accepted()},
          {"commands_rejected", dds.commands_rejected()},
          {"commands_dropped", dds.commands_dropped()}};
}

void print_summary(std::FILE* out, const DaemonConfig& c, const Simulation& sim,
                   const TelemetrySnapshot& t, const LoopControl& control, const TraceWriter* trace,
                   const DdsInterface* dds) {
  std::fprintf(out,
               "lauvsimd summary: mode %s, %d vehicle(s), %lld ticks, sim %.3f s, wall %.3f s, "
               "real-time factor %.2f\n",
               to_string(c.mode), sim.vehicle_count(), static_cast<long long>(t.ticks),
               t.sim_time_s, t.wall_time_s, t.real_time_factor);
  if (t.wakeup.samples > 0) {
    std::fprintf(
        out, "  wake-up latency (us): min %.1f mean %.1f p50 %.1f p99 %.1f p99.9 %.1f max %.1f\n",
        t.wakeup.min, t.wakeup.mean, t.wakeup.p50, t.wakeup.p99, t.wakeup.p999, t.wakeup.max);
  } else {
    std::fprintf(out, "  wake-up latency: not measured (mode %s is not paced by the clock)\n",
                 to_string(c.mode));
  }
  std::fprintf(
      out, "  execution per tick (us): min %.1f mean %.1f p50 %.1f p99 %.1f p99.9 %.1f max %.1f\n",
      t.exec.min, t.exec.mean, t.exec.p50, t.exec.p99, t.exec.p999, t.exec.max);
  std::fprintf(out,
               "  loop CPU load: mean %.2f%% max %.2f%% of the %.1f ms period; deadline misses "
               "%lld, overruns %lld\n",
               t.cpu_load_pct, t.max_cpu_load_pct,
               static_cast<double>(c.loop.period.count()) * 1e-6,
               static_cast<long long>(t.deadline_misses), static_cast<long long>(t.overruns));
  const platform::ThreadRusage& r = control.steady_rusage;
  std::fprintf(out,
               "  loop thread after warm-up: %lld minor + %lld major page faults, %lld voluntary + "
               "%lld involuntary context switches\n",
               static_cast<long long>(r.minor_faults), static_cast<long long>(r.major_faults),
               static_cast<long long>(r.voluntary_switches),
               static_cast<long long>(r.involuntary_switches));
  if (trace) {
    std::fprintf(out, "  trace: %lld rows, %lld dropped, %lld lost to write errors\n",
                 static_cast<long long>(trace->rows()),
                 static_cast<long long>(control.trace_dropped.load()),
                 static_cast<long long>(trace->failed_rows()));
  }
  if (dds) {
    const nlohmann::json j = dds_json(*dds, sim);
    std::fprintf(out,
                 "  DDS (domain %u): %llu samples written, %llu write errors, %lld refused by a "
                 "full queue; commands %llu accepted, %llu rejected, %llu dropped\n",
                 c.dds.domain, j["samples_written"].get<unsigned long long>(),
                 j["write_errors"].get<unsigned long long>(),
                 j["samples_refused_by_queue"].get<long long>(),
                 j["commands_accepted"].get<unsigned long long>(),
                 j["commands_rejected"].get<unsigned long long>(),
                 j["commands_dropped"].get<unsigned long long>());
  }
  for (int v = 0; v < sim.vehicle_count(); ++v) {
    const TruthSample s = sim.truth(v);
    std::fprintf(
        out,
        "  %s: position (%.3f, %.3f, %.3f) m, attitude (%.2f, %.2f, %.2f) deg, u %.3f m/s, "
        "%.0f rpm\n",
        c.vehicles[static_cast<std::size_t>(v)].name.c_str(), s.eta[0], s.eta[1], s.eta[2],
        s.eta[3] * 180 / M_PI, s.eta[4] * 180 / M_PI, s.eta[5] * 180 / M_PI, s.nu[0], s.rpm);
  }
  std::fprintf(out, "state-hash: %s\n", sim.state_hash().hex().c_str());
  std::fflush(out);
}

nlohmann::json summary_json(const DaemonConfig& c, const Simulation& sim,
                            const TelemetrySnapshot& t, const LoopControl& control,
                            const RealtimeReport& rt, const TraceWriter* trace,
                            const DdsInterface* dds) {
  nlohmann::json vehicles = nlohmann::json::array();
  for (int v = 0; v < sim.vehicle_count(); ++v) {
    const TruthSample s = sim.truth(v);
    vehicles.push_back({{"name", c.vehicles[static_cast<std::size_t>(v)].name},
                        {"eta", s.eta},
                        {"nu", s.nu},
                        {"rpm", s.rpm},
                        {"fins", s.fins}});
  }
  const platform::ThreadRusage& r = control.steady_rusage;
  return {{"config", c.source},
          {"mode", to_string(c.mode)},
          {"seed", c.seed},
          {"period_ns", c.loop.period.count()},
          {"ticks", sim.tick()},
          {"sim_time_ns", sim.sim_time_ns()},
          {"state_hash", sim.state_hash().hex()},
          {"telemetry", t.to_json()},
          {"realtime",
           {{"policy", platform::to_string(rt.policy)},
            {"priority", rt.priority},
            {"cpus", rt.cpus},
            {"memory_locked", rt.memory_locked},
            {"kernel_preemption", platform::to_string(rt.kernel.model)},
            {"degraded", rt.degraded()},
            {"refusals", rt.refusals}}},
          {"loop_thread_after_warmup",
           {{"minor_faults", r.minor_faults},
            {"major_faults", r.major_faults},
            {"voluntary_switches", r.voluntary_switches},
            {"involuntary_switches", r.involuntary_switches}}},
          {"trace_rows", trace ? trace->rows() : 0},
          {"trace_dropped", control.trace_dropped.load()},
          {"commands_applied", sim.commands_applied()},
          {"dds", dds ? dds_json(*dds, sim) : nlohmann::json(nullptr)},
          {"vehicles", vehicles}};
}

// Every topic of the catalogue, for every vehicle: what is published and what
// is received (commands, acknowledgements) alike.
std::unique_ptr<recording::DdsRecorder> start_recording(const DaemonConfig& c,
                                                        const dds::Participant& p,
                                                        const std::filesystem::path& path) {
  std::vector<std::string> names;
  for (const VehicleConfig& v : c.vehicles)
    names.push_back(v.name);
  const std::vector<recording::RecordedTopic> topics =
      recording::catalogue_topics(drivers::topic_catalogue(), names);
  recording::DdsRecorderOptions o;
  o.profile = "lauvsim";
  return std::make_unique<recording::DdsRecorder>(p, topics, path, o);
}

void send(const platform::Status& s, const char* what) {
  if (!s.ok())
    spdlog::warn("sd_notify {}: {}", what, s.error().message);
}

}  // namespace

int run_daemon(const DaemonOptions& options) {
  Scenario scenario;
  DaemonConfig config;
  try {
    config = load_configuration(options, scenario);
  } catch (const model::VehicleFileError& e) {  // before its base, ConfigFileError
    std::fprintf(stderr, "lauvsimd: invalid vehicle file: %s\n", e.what());
    return kExitConfig;
  } catch (const model::ConfigFileError& e) {
    if (e.file() == "command line") {  // a value of an option: the usage's error
      std::fprintf(stderr, "lauvsimd: invalid option: %s: %s\n", e.key().c_str(),
                   e.problem().c_str());
      return kExitUsage;
    }
    std::fprintf(stderr, "lauvsimd: invalid configuration: %s\n", e.what());
    return kExitConfig;
  }
  if (options.check_config) {
    std::printf("%s: configuration OK: %zu vehicle(s), mode %s, period %.3f ms, seed %llu%s\n",
                config.source.c_str(), config.vehicles.size(), to_string(config.mode),
                static_cast<double>(config.loop.period.count()) * 1e-6,
                static_cast<unsigned long long>(config.seed),
                config.scenario.empty() ? ""
                                        : (", scenario " + config.scenario.string() + " (" +
                                           std::to_string(scenario.events().size()) + " commands)")
                                              .c_str());
    return kExitOk;
  }

  try {
    const std::string sink = setup_logging(config.logging);
    spdlog::info("lauvsimd {} starting: {} ({} vehicle(s), mode {}, seed {}), logging to {}",
                 LAUVSIM_VERSION, config.source, config.vehicles.size(), to_string(config.mode),
                 config.seed, sink);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lauvsimd: cannot set up logging: %s\n", e.what());
    return kExitConfig;
  }

  // Signals are taken synchronously by the supervisor: block them before any
  // thread exists so every thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  for (int s : {SIGTERM, SIGINT, SIGUSR1, SIGUSR2})
    sigaddset(&signals, s);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  auto notifier = platform::SystemdNotifier::from_environment();
  if (!notifier.ok()) {
    spdlog::error("{}", notifier.error().message);
    return kExitConfig;
  }

  RealtimeReport rt;
  rt.kernel = platform::detect_kernel_preemption();
  prepare_memory(config, rt);
  const bool required =
      config.mode == RunMode::kRealtime && config.loop.realtime == RealtimeRequirement::kRequired;
  if (required && rt.degraded()) {
    for (const auto& r : rt.refusals)
      spdlog::critical("real-time refused: {}", r);
    spdlog::critical("loop.realtime is 'required': refusing to start");
    return kExitFailure;
  }

  std::unique_ptr<Simulation> sim;
  std::unique_ptr<TraceWriter> trace;
  try {
    sim = std::make_unique<Simulation>(config, scenario);
    if (!options.trace.empty()) {
      std::vector<std::string> names;
      for (const auto& v : config.vehicles)
        names.push_back(v.name);
      trace = std::make_unique<TraceWriter>(options.trace, names);
    }
  } catch (const std::exception& e) {
    spdlog::error("cannot start: {}", e.what());
    return kExitFailure;
  }

  platform::SpscQueue<TickSample> samples(kSampleQueue);
  std::unique_ptr<platform::SpscQueue<TruthSample>> truth;
  if (trace)
    truth = std::make_unique<platform::SpscQueue<TruthSample>>(kTruthQueue);
  platform::SpscQueue<ActuatorCommandEvent> commands(kCommandQueue);
  LoopLog loop_log;
  LockstepGate gate;
  LoopControl control;
  std::unique_ptr<platform::SpscQueue<drivers::OutgoingSample>> outgoing;
  std::unique_ptr<QueueSink> outgoing_sink;
  std::unique_ptr<DdsInterface> dds;
  std::unique_ptr<recording::DdsRecorder> recorder;
  if (config.dds.enabled) {
    try {
      outgoing = std::make_unique<platform::SpscQueue<drivers::OutgoingSample>>(kOutgoingQueue);
      outgoing_sink = std::make_unique<QueueSink>(*outgoing, config.mode != RunMode::kRealtime);
      dds = std::make_unique<DdsInterface>(config, *outgoing, commands, &gate);
    } catch (const std::exception& e) {
      spdlog::critical("cannot start the DDS side (domain {}): {}", config.dds.domain, e.what());
      return kExitFailure;
    }
    if (!options.record.empty()) {
      try {
        recorder = start_recording(config, dds->participant(), options.record);
      } catch (const std::exception& e) {
        spdlog::critical("cannot record to '{}': {}", options.record.string(), e.what());
        return kExitFailure;
      }
      spdlog::info(
          "recording every DDS sample to {} (valid up to the last chunk, flushed every "
          "second, even if killed)",
          options.record.string());
    }
    spdlog::info("DDS: domain {}, {}; {} vehicle(s), topics '<vehicle>/<device>'",
                 config.dds.domain,
                 config.dds.profile.empty() ? std::string("loopback profile (lo, no multicast)")
                                            : "profile " + config.dds.profile.string(),
                 config.vehicles.size());
  }
  LoopRunner runner(
      config, *sim, control,
      LoopChannels{&samples, truth.get(), &commands, &loop_log, &gate, outgoing_sink.get()},
      max_ticks_of(config));
  OutputPump pump(loop_log, truth.get(), trace.get(), control, config);
  std::thread output([&pump] {
    pthread_setname_np(pthread_self(), "lauvsim-output");
    pump.run();
  });

  Telemetry telemetry(config.loop.period);
  telemetry.start(MonotonicClock::now());
  if (dds)
    dds->start(control.finished, *outgoing_sink);
  platform::RtThread loop = start_loop_thread(
      config, [&runner] { runner.run(); }, rt, required);
  for (const std::string& line : rt.describe()) {
    if (line.starts_with("refused:")) {
      spdlog::warn("{}", line);
    } else {
      spdlog::info("{}", line);
    }
  }
  if (!loop.joinable()) {
    spdlog::critical("cannot start the loop thread; refusing to start");
    control.finished.store(true);
    output.join();
    if (dds)
      dds->join();
    return kExitFailure;
  }
  if (config.mode == RunMode::kRealtime && rt.degraded()) {
    spdlog::warn(
        "running DEGRADED: real-time was refused (see above); timing figures will not be those "
        "of the vehicle. Set loop.realtime: required to refuse instead.");
  } else if (config.mode != RunMode::kRealtime) {
    spdlog::info("mode {}: the loop runs SCHED_OTHER; real-time scheduling is for mode realtime",
                 to_string(config.mode));
  }
  if (config.mode == RunMode::kLockstep && !dds) {
    spdlog::warn(
        "mode lockstep with dds.enabled false: nothing grants ticks, the loop waits at tick 0");
  }

  while (!control.running.load(std::memory_order_acquire)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  send(notifier->ready(), "READY");
  spdlog::info("ready: world with {} vehicle(s), loop running, period {:.3f} ms",
               sim->vehicle_count(), static_cast<double>(config.loop.period.count()) * 1e-6);

  const Duration ping = notifier->watchdog_ping_interval().value_or(Duration{0});
  auto next_telemetry = MonotonicClock::now() + config.telemetry.period;
  auto next_ping = MonotonicClock::now();
  std::int64_t ticks_at_last_ping = -1;
  bool stall_reported = false;
  const timespec wait{
      0, std::chrono::duration_cast<std::chrono::nanoseconds>(kSupervisorPeriod).count()};
  auto drain_samples = [&] {
    TickSample s;
    while (samples.try_pop(s))
      telemetry.record(s);
  };

  while (!control.finished.load(std::memory_order_acquire)) {
    siginfo_t info;
    const int sig = sigtimedwait(&signals, &info, &wait);
    if (sig == SIGTERM || sig == SIGINT) {
      spdlog::info("{}: stopping at the next tick boundary", sig == SIGTERM ? "SIGTERM" : "SIGINT");
      send(notifier->stopping(), "STOPPING");
      control.stop.store(true, std::memory_order_release);
      gate.wake();
    } else if (sig == SIGUSR1) {
      drain_samples();
      spdlog::info(
          "statistics so far: {}",
          telemetry.total(control.ticks.load() * config.loop.period.count(), MonotonicClock::now())
              .status_line());
    } else if (sig == SIGUSR2) {
      const bool stall = !control.stall.load();
      control.stall.store(stall, std::memory_order_release);
      spdlog::warn("SIGUSR2: loop {} (fault injection)", stall ? "held" : "released");
    }
    if (dds && dds->stop_requested() && !control.stop.load()) {
      control.stop.store(true, std::memory_order_release);
      gate.wake();
    }
    drain_samples();
    const auto now = MonotonicClock::now();
    const std::int64_t ticks = control.ticks.load(std::memory_order_acquire);
    if (now >= next_telemetry) {
      telemetry.count_dropped(control.samples_dropped.exchange(0));
      const TelemetrySnapshot t = telemetry.take_interval(ticks * config.loop.period.count(), now);
      spdlog::info("telemetry: {}", t.status_line());
      send(notifier->status(t.status_line()), "STATUS");
      if (dds)
        dds->publish_telemetry(t, ticks, ticks * config.loop.period.count(), rt.degraded());
      next_telemetry += config.telemetry.period;
      if (next_telemetry < now)
        next_telemetry = now + config.telemetry.period;
    }
    if (ping.count() > 0 && now >= next_ping) {
      // Feed the watchdog only if the loop advanced (or waits for a
      // lock-step permit by design): a stalled loop gets the unit restarted.
      if (ticks != ticks_at_last_ping || gate.waiting()) {
        send(notifier->watchdog(), "WATCHDOG");
        ticks_at_last_ping = ticks;
        stall_reported = false;
      } else if (!stall_reported) {
        spdlog::error("loop stalled at tick {}: not feeding the watchdog", ticks);
        stall_reported = true;
      }
      next_ping = now + ping;
    }
  }
  if (!control.stop.load())
    send(notifier->stopping(), "STOPPING");
  loop.join();
  output.join();
  if (dds)
    dds->join();
  bool recording_failed = false;
  if (recorder) {
    recording_failed = !recorder->stop();
    if (recording_failed) {
      spdlog::error("recording {}: {}", options.record.string(), recorder->error());
    } else {
      spdlog::info("recording {}: {} samples", options.record.string(), recorder->total_recorded());
    }
  }
  drain_samples();
  telemetry.count_dropped(control.samples_dropped.exchange(0));
  const TelemetrySnapshot total = telemetry.total(sim->sim_time_ns(), MonotonicClock::now());
  spdlog::info("finished: {}", total.status_line());
  print_summary(stdout, config, *sim, total, control, trace.get(), dds.get());
  if (!options.json_summary.empty()) {
    std::ofstream f(options.json_summary);
    f << summary_json(config, *sim, total, control, rt, trace.get(), dds.get()).dump(2) << "\n";
    f.close();  // errors of the final flush show only here
    if (!f) {
      spdlog::error("cannot write the JSON summary '{}'", options.json_summary.string());
      return kExitFailure;
    }
  }
  spdlog::info("state-hash: {}", sim->state_hash().hex());
  if (loop_log.dropped() > 0) {
    spdlog::warn("{} loop log event(s) dropped (log queue full)", loop_log.dropped());
  }
  const bool lockstep_failed = dds && dds->lockstep_failed();
  return pump.failed() || control.failed.load() || lockstep_failed || recording_failed
             ? kExitFailure
             : kExitOk;
}

}  // namespace lauv::daemon
