// lauvsim-console: the shore operator's view of the vehicles on a DDS domain
// (the shore side of lauvsim-bridge, or a daemon's own domain), with the
// abort. Interactive (a terminal screen), or one line per update for
// scripts (--lines), or a single abort (--abort). docs/shore.md.
#include <signal.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "abort_sender.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/dds/dds_error.hpp"
#include "shore_subscriber.hpp"
#include "terminal_screen.hpp"
#include "view_text.hpp"

namespace {

using namespace lauv::console;

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  g_stop.store(true);
}

// The shore domain of config/bridge/shore-link.yaml.
constexpr std::uint32_t kShoreDomain = 74;
constexpr auto kPoll = std::chrono::milliseconds(50);

struct Options {
  std::uint32_t domain = kShoreDomain;
  std::string profile;
  lauv::dds::SecurityFiles security;  // --security DIR's files; none: off
  std::vector<std::string> vehicles;
  bool lines = false;
  std::string abort_vehicle;
  std::string reason = "operator abort (lauvsim-console)";
  double refresh_s = 0.5;
  double duration_s = 0;
  double abort_timeout_s = 30;
  StalePolicy stale;
};

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

bool time_is_up(const Options& o, Clock::time_point start, Clock::time_point now) {
  return o.duration_s > 0 && now - start >= seconds(o.duration_s);
}

// --lines: a vehicle's line when something about it changed (a sample, a
// stream turning stale), at most once per refresh period.
int run_lines(const Options& o, ShoreSubscriber& sub, ViewSet& views) {
  struct Printed {
    std::uint64_t updates = 0;
    std::string stale;
    Clock::time_point at{};
  };
  std::map<std::string, Printed> printed;
  const auto start = Clock::now();
  while (!g_stop.load()) {
    const auto now = Clock::now();
    sub.poll(views, now);
    for (const auto& [name, v] : views.vehicles()) {
      if (!o.vehicles.empty() &&
          std::find(o.vehicles.begin(), o.vehicles.end(), name) == o.vehicles.end())
        continue;
      Printed& p = printed[name];
      std::string stale = v.stale_streams(now, o.stale);
      if (v.updates == 0 || (v.updates == p.updates && stale == p.stale) ||
          now - p.at < seconds(o.refresh_s))
        continue;
      std::printf("%s\n", update_line(v, now, o.stale).c_str());
      std::fflush(stdout);
      p = {v.updates, std::move(stale), now};
    }
    if (time_is_up(o, start, now))
      break;
    std::this_thread::sleep_for(kPoll);
  }
  return 0;
}

// --abort: send, wait for the vehicle to report ABORTED. What the operator
// reads on the way (stderr) and at the end (stdout) says whether anyone
// carries the abort: abort_status.hpp.
int run_abort(const Options& o, ShoreSubscriber& sub, ViewSet& views) {
  AbortSender aborts(sub.participant());
  const auto start = Clock::now();
  aborts.send(o.abort_vehicle, o.reason, start);
  while (!g_stop.load()) {
    const auto now = Clock::now();
    sub.poll(views, now);
    aborts.update(views, now);
    const AbortStatus s = aborts.status(o.abort_vehicle);
    if (s.state == AbortState::kConfirmed) {
      std::printf("abort %s: confirmed, thruster ABORTED\n", o.abort_vehicle.c_str());
      return 0;
    }
    if (s.state == AbortState::kFailed) {
      std::printf("abort %s: FAILED: %s\n", o.abort_vehicle.c_str(), s.error.c_str());
      return 1;
    }
    if (now - start >= seconds(o.abort_timeout_s)) {
      // No reader at the end is no bridge, however short the timeout was.
      const std::string link = s.matched == 0 && !s.ever_matched
                                   ? "NO BRIDGE: no reader of the abort matched"
                                   : abort_link_text(s, now);
      std::printf("abort %s: NOT confirmed after %g s; %s\n", o.abort_vehicle.c_str(),
                  o.abort_timeout_s, link.c_str());
      return 1;
    }
    std::this_thread::sleep_for(kPoll);
  }
  return 1;
}

int run_screen(const Options& o, ShoreSubscriber& sub, ViewSet& views,
               const std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt>& log) {
  AbortSender aborts(sub.participant());
  TerminalScreen screen;
  bool quit_asked = false;  // q once with an abort pending: warned
  const std::string heading =
      "lauvsim-console   DDS domain " + std::to_string(o.domain) + "   " +
      (o.profile.empty() ? std::string("built-in loopback profile") : o.profile);
  const auto start = Clock::now();
  auto next_draw = start;
  while (!g_stop.load()) {
    const auto now = Clock::now();
    sub.poll(views, now);
    aborts.update(views, now);
    if (now >= next_draw) {
      screen.draw(views, aborts, heading, log->last_formatted(4), now, o.stale);
      next_draw = now + seconds(o.refresh_s);
    }
    const KeyAction key = screen.handle_key(static_cast<int>(kPoll.count()), views);
    if (key != KeyAction::kNone)
      next_draw = Clock::now();  // show what the key did at once
    if (key == KeyAction::kTerminalGone) {
      spdlog::warn("console: the terminal hung up; stopping");
      return 0;
    }
    if (key == KeyAction::kQuit) {
      if (aborts.pending() == 0 || quit_asked)
        return 0;
      quit_asked = true;
      screen.set_notice(
          "An abort is not confirmed yet: quitting drops it. q again to quit anyway.");
      continue;
    }
    if (key != KeyAction::kNone && quit_asked) {
      quit_asked = false;
      screen.set_notice("");
    }
    if (key == KeyAction::kAbortConfirmed)
      aborts.send(screen.selected(), o.reason, Clock::now());
    if (time_is_up(o, start, now))
      break;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = lauv::cli;
  CLI::App app{
      "lauvsim-console: the shore operator's view of the simulated vehicles, and their abort",
      "lauvsim-console"};
  cli::use_conventions(app,
                       "0 quit or abort confirmed, 1 abort not confirmed, 64 usage (also: no "
                       "terminal without --lines), 66 no such input file, 69 DDS unavailable");
  Options o;
  app.add_option("--domain", o.domain, "DDS domain id (74: the bridge's shore side)")
      ->check(cli::domain_id());
  app.add_option("--profile", o.profile,
                 "Cyclone XML profile (config/cyclonedds/shore-link.xml); \"\": loopback")
      ->check(cli::input_file("--profile", cli::EmptyValue::kMeansBuiltIn));
  cli::add_security_option(app, o.security);
  const CLI::Validator vehicle_name = cli::vehicle_name();
  app.add_option("--vehicle", o.vehicles, "follow this vehicle before it is discovered (repeat)")
      ->check(vehicle_name);
  auto* lines =
      app.add_flag("--lines", o.lines, "no screen: one key=value line per update on stdout");
  app.add_option("--abort", o.abort_vehicle,
                 "send an abort to this vehicle, wait for it to report ABORTED, exit")
      ->check(vehicle_name)
      ->excludes(lines);
  app.add_option("--reason", o.reason, "the abort's reason (for the vehicle's log, <= 63 bytes)")
      ->check(CLI::Validator(
          [](std::string& r) {
            return r.size() <= 63 ? std::string() : "the reason is longer than 63 bytes";
          },
          "TEXT of <= 63 bytes"));
  app.add_option("--abort-timeout", o.abort_timeout_s, "seconds to wait for the confirmation")
      ->check(cli::finite_within(0.1, 86400));
  app.add_option("--refresh", o.refresh_s, "seconds between redraws, or between a vehicle's lines")
      ->check(cli::finite_within(0.05, 60));
  app.add_option("--duration", o.duration_s,
                 "stop after this many seconds (0: until q or a signal)")
      ->check(cli::finite_within(0, 1e6));
  app.add_option("--stale-factor", o.stale.factor,
                 "stale after this many of the stream's own intervals")
      ->check(cli::finite_within(1, 100));
  app.add_option("--stale-min", o.stale.min_s, "but never sooner than this, s")
      ->check(cli::finite_within(0.01, 3600));
  if (const std::optional<int> code = cli::parse(app, argc, argv))
    return *code;

  // The screen owns the terminal: its log goes into the screen's last lines;
  // otherwise to stderr (stdout carries the lines).
  const bool screen = !o.lines && o.abort_vehicle.empty();
  auto ring = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(16);
  if (screen)
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("lauvsim-console", ring));
  else
    spdlog::set_default_logger(spdlog::stderr_color_mt("lauvsim-console"));
  ring->set_pattern("%H:%M:%S %l %v");

  if (screen && (isatty(STDIN_FILENO) == 0 || isatty(STDOUT_FILENO) == 0)) {
    std::fprintf(stderr, "lauvsim-console: not a terminal; use --lines for scripts\n");
    return cli::kExitUsage;
  }
  // Before ncurses starts: it keeps handlers that are already installed.
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGTERM, SIGINT, SIGHUP})
    sigaction(s, &sa, nullptr);
  try {
    lauv::dds::DomainConfig domain;
    domain.domain_id = o.domain;
    domain.profile = o.profile;
    domain.security = o.security;
    ShoreSubscriber sub(domain);
    ViewSet views;
    for (const std::string& v : o.vehicles)
      sub.watch(v, views);
    if (!o.abort_vehicle.empty()) {
      sub.watch(o.abort_vehicle, views);
      return run_abort(o, sub, views);
    }
    if (o.lines)
      return run_lines(o, sub, views);
    const int rc = run_screen(o, sub, views, ring);
    // The screen is gone: what was logged on it (vehicles found, aborts sent
    // and confirmed, errors) stays on the terminal.
    for (const std::string& line : ring->last_formatted())
      std::fprintf(stderr, "%s", line.c_str());
    return rc;
  } catch (const lauv::dds::DdsError& e) {
    std::fprintf(stderr, "lauvsim-console: %s\n", e.what());
    return cli::kExitUnavailable;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lauvsim-console: %s\n", e.what());
    return cli::kExitFailed;
  }
}
