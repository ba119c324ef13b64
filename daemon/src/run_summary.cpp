#include "lauv/daemon/run_summary.hpp"

#include <cmath>

namespace lauv::daemon {
namespace {

nlohmann::json dds_json(const DdsSummary& d) {
  return {{"samples_written", d.samples_written},
          {"write_errors", d.write_errors},
          {"max_backlog", d.max_backlog},
          {"samples_refused_by_queue", d.samples_refused_by_queue},
          {"commands_accepted", d.commands_accepted},
          {"commands_rejected", d.commands_rejected},
          {"commands_dropped", d.commands_dropped},
          {"other_publishers", d.other_publishers},
          {"ros2", d.ros2 ? nlohmann::json{{"messages_written", d.ros2_written},
                                           {"write_errors", d.ros2_write_errors}}
                          : nlohmann::json(nullptr)}};
}

}  // namespace

void RunSummary::write_text(std::FILE* out) const {
  const TelemetrySnapshot& t = telemetry;
  std::fprintf(out,
               "lauvsimd summary: mode %s, %zu vehicle(s), %lld ticks, sim %.3f s, wall %.3f s, "
               "real-time factor %.2f\n",
               to_string(mode), vehicles.size(), static_cast<long long>(t.ticks), t.sim_time_s,
               t.wall_time_s, t.real_time_factor);
  if (t.wakeup.samples > 0) {
    std::fprintf(
        out, "  wake-up latency (us): min %.1f mean %.1f p50 %.1f p99 %.1f p99.9 %.1f max %.1f\n",
        t.wakeup.min, t.wakeup.mean, t.wakeup.p50, t.wakeup.p99, t.wakeup.p999, t.wakeup.max);
  } else {
    std::fprintf(out, "  wake-up latency: not measured (mode %s is not paced by the clock)\n",
                 to_string(mode));
  }
  std::fprintf(
      out, "  execution per tick (us): min %.1f mean %.1f p50 %.1f p99 %.1f p99.9 %.1f max %.1f\n",
      t.exec.min, t.exec.mean, t.exec.p50, t.exec.p99, t.exec.p999, t.exec.max);
  std::fprintf(out,
               "  loop CPU load: mean %.2f%% max %.2f%% of the %.1f ms period; deadline misses "
               "%lld, overruns %lld\n",
               t.cpu_load_pct, t.max_cpu_load_pct, static_cast<double>(period_ns) * 1e-6,
               static_cast<long long>(t.deadline_misses), static_cast<long long>(t.overruns));
  const platform::ThreadRusage& r = loop_after_warmup;
  std::fprintf(out,
               "  loop thread after warm-up: %lld minor + %lld major page faults, %lld voluntary + "
               "%lld involuntary context switches\n",
               static_cast<long long>(r.minor_faults), static_cast<long long>(r.major_faults),
               static_cast<long long>(r.voluntary_switches),
               static_cast<long long>(r.involuntary_switches));
  if (trace) {
    std::fprintf(out, "  trace: %lld rows, %lld dropped, %lld lost to write errors\n",
                 static_cast<long long>(trace->rows), static_cast<long long>(trace->dropped),
                 static_cast<long long>(trace->failed_rows));
  }
  if (dds) {
    std::fprintf(out,
                 "  DDS (domain %u): %llu samples written, %llu write errors, %lld refused by a "
                 "full queue; commands %llu accepted, %llu rejected, %llu dropped\n",
                 dds->domain, static_cast<unsigned long long>(dds->samples_written),
                 static_cast<unsigned long long>(dds->write_errors),
                 static_cast<long long>(dds->samples_refused_by_queue),
                 static_cast<unsigned long long>(dds->commands_accepted),
                 static_cast<unsigned long long>(dds->commands_rejected),
                 static_cast<unsigned long long>(dds->commands_dropped));
    if (dds->ros2)
      std::fprintf(out, "  ROS 2 (dds.ros2): %llu messages written, %llu write errors\n",
                   static_cast<unsigned long long>(dds->ros2_written),
                   static_cast<unsigned long long>(dds->ros2_write_errors));
  }
  for (const VehicleEnd& v : vehicles) {
    const TruthSample& s = v.truth;
    std::fprintf(
        out,
        "  %s: position (%.3f, %.3f, %.3f) m, attitude (%.2f, %.2f, %.2f) deg, u %.3f m/s, "
        "%.0f rpm\n",
        v.name.c_str(), s.eta[0], s.eta[1], s.eta[2], s.eta[3] * 180 / M_PI, s.eta[4] * 180 / M_PI,
        s.eta[5] * 180 / M_PI, s.nu[0], s.rpm);
  }
  std::fprintf(out, "state-hash: %s\n", state_hash.c_str());
  std::fflush(out);
}

nlohmann::json RunSummary::to_json() const {
  nlohmann::json v = nlohmann::json::array();
  for (const VehicleEnd& e : vehicles) {
    v.push_back({{"name", e.name},
                 {"eta", e.truth.eta},
                 {"nu", e.truth.nu},
                 {"rpm", e.truth.rpm},
                 {"fins", e.truth.fins}});
  }
  const platform::ThreadRusage& r = loop_after_warmup;
  return {{"config", config},
          {"mode", to_string(mode)},
          {"seed", seed},
          {"period_ns", period_ns},
          {"ticks", ticks},
          {"sim_time_ns", sim_time_ns},
          {"state_hash", state_hash},
          {"telemetry", telemetry.to_json()},
          {"realtime",
           {{"policy", platform::to_string(realtime.policy)},
            {"priority", realtime.priority},
            {"cpus", realtime.cpus},
            {"memory_locked", realtime.memory_locked},
            {"kernel_preemption", platform::to_string(realtime.kernel.model)},
            {"degraded", realtime.degraded()},
            {"refusals", realtime.refusals}}},
          {"loop_thread_after_warmup",
           {{"minor_faults", r.minor_faults},
            {"major_faults", r.major_faults},
            {"voluntary_switches", r.voluntary_switches},
            {"involuntary_switches", r.involuntary_switches}}},
          {"trace_rows", trace ? trace->rows : 0},
          {"trace_dropped", trace_dropped},
          {"commands_applied", commands_applied},
          {"dds", dds ? dds_json(*dds) : nlohmann::json(nullptr)},
          {"vehicles", v}};
}

}  // namespace lauv::daemon
