#include "lauv/daemon/telemetry.hpp"

#include <algorithm>
#include <cstdio>

namespace lauv::daemon {
namespace {

double us(platform::Duration d) {
  return platform::to_microseconds(d);
}

}  // namespace

LatencyStats LatencyStats::of(const platform::LatencyHistogram& h) {
  LatencyStats s;
  s.samples = h.count();
  if (s.samples == 0)
    return s;
  s.min = us(h.min());
  s.mean = h.mean_ns() * 1e-3;
  s.p50 = us(h.percentile(0.50));
  s.p99 = us(h.percentile(0.99));
  s.p999 = us(h.percentile(0.999));
  s.max = us(h.max());
  return s;
}

nlohmann::json LatencyStats::to_json() const {
  return {{"samples", samples}, {"min", min},   {"mean", mean}, {"p50", p50},
          {"p99", p99},         {"p999", p999}, {"max", max}};
}

nlohmann::json TelemetrySnapshot::to_json() const {
  return {{"wakeup_us", wakeup.to_json()},
          {"exec_us", exec.to_json()},
          {"cpu_load_pct", cpu_load_pct},
          {"max_cpu_load_pct", max_cpu_load_pct},
          {"deadline_misses", deadline_misses},
          {"overruns", overruns},
          {"ticks", ticks},
          {"sim_time_s", sim_time_s},
          {"sim_clock_s", sim_clock_s},
          {"wall_time_s", wall_time_s},
          {"real_time_factor", real_time_factor},
          {"samples_dropped", samples_dropped}};
}

std::string TelemetrySnapshot::status_line() const {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "t=%.2fs ticks=%lld over=%.2fs rtf=%.2f wakeup_us[min %.0f mean %.0f p99 %.0f p99.9 %.0f "
      "max %.0f] exec_us[min %.1f mean %.1f p99 %.1f p99.9 %.1f max %.1f] cpu=%.1f%% "
      "misses=%lld overruns=%lld",
      sim_clock_s, static_cast<long long>(ticks), sim_time_s, real_time_factor, wakeup.min,
      wakeup.mean, wakeup.p99, wakeup.p999, wakeup.max, exec.min, exec.mean, exec.p99, exec.p999,
      exec.max, cpu_load_pct, static_cast<long long>(deadline_misses),
      static_cast<long long>(overruns));
  return buf;
}

Telemetry::Telemetry(platform::Duration period, std::size_t range_us)
    : period_(period),
      total_wakeup_(range_us),
      total_exec_(range_us),
      interval_wakeup_(range_us),
      interval_exec_(range_us) {}

void Telemetry::record(const TickSample& s) {
  if (s.paced) {
    total_wakeup_.record(platform::Duration{s.wakeup_latency_ns});
    interval_wakeup_.record(platform::Duration{s.wakeup_latency_ns});
  }
  total_exec_.record(platform::Duration{s.exec_ns});
  interval_exec_.record(platform::Duration{s.exec_ns});
  for (Counters* c : {&total_, &interval_}) {
    ++c->ticks;
    c->misses += s.missed_deadlines;
    c->overruns += s.overrun ? 1 : 0;
    c->cpu_ns += s.cpu_ns;
    c->max_cpu_ns = std::max(c->max_cpu_ns, s.cpu_ns);
  }
}

TelemetrySnapshot Telemetry::snapshot(const platform::LatencyHistogram& wake,
                                      const platform::LatencyHistogram& exec, const Counters& c,
                                      double sim_s, double wall_s) const {
  TelemetrySnapshot t;
  t.wakeup = LatencyStats::of(wake);
  t.exec = LatencyStats::of(exec);
  const double period_ns = static_cast<double>(period_.count());
  if (c.ticks > 0) {
    t.cpu_load_pct =
        100.0 * static_cast<double>(c.cpu_ns) / (static_cast<double>(c.ticks) * period_ns);
    t.max_cpu_load_pct = 100.0 * static_cast<double>(c.max_cpu_ns) / period_ns;
  }
  t.deadline_misses = c.misses;
  t.overruns = c.overruns;
  t.ticks = c.ticks;
  t.sim_time_s = sim_s;
  t.wall_time_s = wall_s;
  t.real_time_factor = wall_s > 0 ? sim_s / wall_s : 0.0;
  t.samples_dropped = dropped_;
  return t;
}

void Telemetry::start(platform::MonotonicTime now) {
  start_wall_ = interval_wall_ = now;
  started_ = true;
}

TelemetrySnapshot Telemetry::take_interval(std::int64_t sim_time_ns, platform::MonotonicTime now) {
  if (!started_)
    start(now);
  const double sim_s = static_cast<double>(sim_time_ns - interval_sim_ns_) * 1e-9;
  const double wall_s = platform::to_seconds(now - interval_wall_);
  TelemetrySnapshot t = snapshot(interval_wakeup_, interval_exec_, interval_, sim_s, wall_s);
  t.sim_clock_s = static_cast<double>(sim_time_ns) * 1e-9;
  interval_wakeup_.reset();
  interval_exec_.reset();
  interval_ = Counters{};
  interval_wall_ = now;
  interval_sim_ns_ = sim_time_ns;
  return t;
}

TelemetrySnapshot Telemetry::total(std::int64_t sim_time_ns, platform::MonotonicTime now) const {
  const double wall_s = started_ ? platform::to_seconds(now - start_wall_) : 0.0;
  TelemetrySnapshot t =
      snapshot(total_wakeup_, total_exec_, total_, static_cast<double>(sim_time_ns) * 1e-9, wall_s);
  t.sim_clock_s = t.sim_time_s;
  return t;
}

}  // namespace lauv::daemon
