// lauvsim-bridge: forwards a configured set of topics from the vehicle's DDS
// domain to a shore domain (and a short list back, the abort), each at most
// at its rate, and reports the bytes per second it sends against the link's
// budget (docs/shore.md).
#include <signal.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bridge.hpp"
#include "bridge_config.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/dds/dds_error.hpp"
#include "lauv/model/yaml_reader.hpp"

namespace {

using namespace lauv::bridge;
using Clock = Bridge::Clock;

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  g_stop.store(true);
}

struct Options {
  std::string config;
  std::optional<std::uint32_t> vehicle_domain, shore_domain;
  std::optional<std::string> vehicle_profile, shore_profile, vehicle;
  lauv::dds::SecurityFiles security;  // --security DIR's files, both sides; none: the file's
  std::optional<double> budget, report_period;
  std::string json_summary;
  double duration_s = 0;
};

double total_rate(const std::vector<RouteStats>& stats, double window_s) {
  std::uint64_t bytes = 0;
  for (const RouteStats& s : stats)
    bytes += s.window_bytes;
  return static_cast<double>(bytes) / window_s;
}

// One line: the total, the budget, and every topic's share.
void report(const std::vector<RouteStats>& stats, double window_s, double budget,
            std::uint64_t& exceeded) {
  const double total = total_rate(stats, window_s);
  std::string line;
  for (const RouteStats& s : stats) {
    line += fmt::format(" {}{} {:.0f}", s.to == ToWhere::kShore ? ">" : "<", s.topic,
                        static_cast<double>(s.window_bytes) / window_s);
  }
  spdlog::info("bridge: {:.0f} B/s payload (budget {:.0f} B/s):{}", total, budget, line);
  if (budget > 0 && total > budget) {
    ++exceeded;
    spdlog::warn("bridge: budget exceeded: {:.0f} B/s > {:.0f} B/s over the last {:.1f} s", total,
                 budget, window_s);
  }
}

nlohmann::json summary(const BridgeConfig& c, const std::vector<RouteStats>& stats,
                       double elapsed_s, std::uint64_t exceeded) {
  nlohmann::json topics = nlohmann::json::array();
  std::uint64_t bytes = 0;
  for (const RouteStats& s : stats) {
    bytes += s.bytes;
    topics.push_back({{"topic", s.topic},
                      {"direction", s.to == ToWhere::kShore ? "to_shore" : "to_vehicle"},
                      {"rate_hz", s.rate_hz},
                      {"received", s.received},
                      {"sent", s.sent},
                      {"bytes", s.bytes},
                      {"sample_bytes", s.last_sample_bytes},
                      {"bytes_per_s", elapsed_s > 0 ? static_cast<double>(s.bytes) / elapsed_s : 0},
                      {"write_errors", s.write_errors}});
  }
  return {{"vehicle_domain", c.vehicle_side.domain_id},
          {"shore_domain", c.shore_side.domain_id},
          {"elapsed_s", elapsed_s},
          {"budget_bytes_per_s", c.budget_bytes_per_s},
          {"bytes_per_s", elapsed_s > 0 ? static_cast<double>(bytes) / elapsed_s : 0},
          {"budget_exceeded_reports", exceeded},
          {"topics", topics}};
}

int run(const Options& o) {
  // Read, replace what the command line gives, then the one validation: a
  // bad value from either is "file:line: key: ..." or "command line: --option: ...".
  lauv::model::ConfigOrigin origin;
  BridgeConfig c = read_config(o.config, origin);
  auto replace = [&](auto& value, const auto& option, const char* key, const char* name) {
    if (option) {
      value = *option;
      origin.override_key(key, name);
    }
  };
  replace(c.vehicle, o.vehicle, "vehicle", "--vehicle");
  replace(c.vehicle_side.domain_id, o.vehicle_domain, "vehicle_side.domain", "--vehicle-domain");
  replace(c.shore_side.domain_id, o.shore_domain, "shore_side.domain", "--shore-domain");
  replace(c.vehicle_side.profile, o.vehicle_profile, "vehicle_side.profile", "--vehicle-profile");
  replace(c.shore_side.profile, o.shore_profile, "shore_side.profile", "--shore-profile");
  if (o.security.enabled()) {
    c.vehicle_side.security = c.shore_side.security = o.security;
    origin.override_key("vehicle_side.security", "--security");
    origin.override_key("shore_side.security", "--security");
  }
  replace(c.budget_bytes_per_s, o.budget, "budget_bytes_per_s", "--budget");
  replace(c.report_period_s, o.report_period, "report_period_s", "--report-period");
  validate(c, origin);

  Bridge bridge(c);
  spdlog::info(
      "bridge: vehicle domain {} ({}), shore domain {} ({}), {} topics, budget {:.0f} B/s",
      c.vehicle_side.domain_id,
      c.vehicle_side.profile.empty() ? "built-in loopback" : c.vehicle_side.profile.string(),
      c.shore_side.domain_id,
      c.shore_side.profile.empty() ? "built-in loopback" : c.shore_side.profile.string(),
      c.to_shore.size() + c.to_vehicle.size(), c.budget_bytes_per_s);

  const auto start = Clock::now();
  const auto report_period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(c.report_period_s));
  auto next_report = start + report_period;
  std::uint64_t exceeded = 0;
  // 100 Hz polling: fine against rates of a few Hz, and it never waits on DDS.
  constexpr auto kPoll = std::chrono::milliseconds(10);
  auto next = start;
  while (!g_stop.load()) {
    const auto now = Clock::now();
    bridge.poll(now);
    if (now >= next_report) {
      report(bridge.stats(),
             std::chrono::duration<double>(now - (next_report - report_period)).count(),
             c.budget_bytes_per_s, exceeded);
      bridge.reset_window();
      next_report += report_period;
    }
    if (o.duration_s > 0 && now - start >= std::chrono::duration<double>(o.duration_s))
      break;
    next += kPoll;
    if (next < now)
      next = now;
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(next.time_since_epoch());
    timespec ts{static_cast<time_t>(ns.count() / 1'000'000'000),
                static_cast<long>(ns.count() % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  const nlohmann::json j = summary(c, bridge.stats(), elapsed, exceeded);
  spdlog::info("bridge: stopped after {:.1f} s, {:.0f} B/s payload on average", elapsed,
               j["bytes_per_s"].get<double>());
  if (!o.json_summary.empty()) {
    std::ofstream f(o.json_summary);
    f << j.dump(2) << "\n";
    if (!f) {
      spdlog::error("bridge: cannot write the summary '{}'", o.json_summary);
      return lauv::cli::kExitCantCreate;
    }
  }
  return lauv::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = lauv::cli;
  CLI::App app{"lauvsim-bridge: forwards vehicle topics to a shore DDS domain, rate-limited",
               "lauvsim-bridge"};
  cli::use_conventions(app,
                       "0 stopped, 64 usage, 66 no such input file, 69 DDS unavailable, 73 cannot "
                       "create an output file, 78 invalid configuration");
  // Most values replace the file's: their defaults are the file's.
  app.option_defaults()->always_capture_default(false);
  Options o;
  app.add_option("--config", o.config, "bridge configuration (config/bridge/shore-link.yaml)")
      ->required()
      ->check(cli::input_file("--config"));
  // The name and domains are checked with the file's, by its rules (run()).
  app.add_option("--vehicle", o.vehicle, "vehicle name (replaces the file's)");
  const std::string ids = " (0.." + std::to_string(lauv::dds::kMaxDomainId) + ")";
  app.add_option("--vehicle-domain", o.vehicle_domain, "the daemon's DDS domain id" + ids);
  app.add_option("--shore-domain", o.shore_domain, "the shore's DDS domain id" + ids);
  app.add_option("--vehicle-profile", o.vehicle_profile,
                 "Cyclone XML for the vehicle side (\"\": built-in loopback)")
      ->check(cli::input_file("--vehicle-profile", cli::EmptyValue::kMeansBuiltIn));
  app.add_option("--shore-profile", o.shore_profile,
                 "Cyclone XML for the shore side (\"\": built-in loopback)")
      ->check(cli::input_file("--shore-profile", cli::EmptyValue::kMeansBuiltIn));
  cli::add_security_option(app, o.security)
      ->description(
          "DDS Security on both sides: the bridge's identity directory "
          "(scripts/lauvsim-pki issue; docs/security.md); none: the file's");
  app.add_option("--budget", o.budget,
                 "link budget, bytes/s of serialized payload (0: none; default: the file's, "
                 "else 1000)");
  app.add_option("--report-period", o.report_period, "seconds between the bytes/s log lines");
  app.add_option("--json-summary", o.json_summary, "write the per-topic figures here on exit")
      ->check(cli::output_file("--json-summary"));
  app.add_option("--duration", o.duration_s, "stop after this many seconds (0: run until a signal)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  if (const std::optional<int> code = cli::parse(app, argc, argv))
    return *code;
  // The log goes to stderr (the journal under systemd); stdout stays free.
  spdlog::set_default_logger(spdlog::stderr_color_mt("lauvsim-bridge"));

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  try {
    return run(o);
  } catch (const lauv::model::ConfigFileError& e) {
    spdlog::error("lauvsim-bridge: {}", e.what());
    return e.from_command_line() ? cli::kExitUsage : cli::kExitConfig;
  } catch (const lauv::dds::DdsError& e) {
    spdlog::error("lauvsim-bridge: {}", e.what());
    return cli::kExitUnavailable;
  } catch (const std::exception& e) {
    spdlog::error("lauvsim-bridge: {}", e.what());
    return cli::kExitFailed;
  }
}
