// lauvsim-foxglove: a live view of the vehicles in Foxglove. It joins a DDS
// domain (a daemon's own, or the shore side of lauvsim-bridge) and serves
// what is published there over the Foxglove WebSocket protocol, as a process
// of its own: never the daemon's, so a viewer cannot disturb the loop.
// docs/foxglove.md.
#include <signal.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>

#include "dds_channels.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/cli/vehicle_file_option.hpp"
#include "lauv/dds/dds_error.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "websocket_server.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  g_stop.store(true);
}

/// How often DDS is polled: every sample waits at most this long.
constexpr auto kPoll = std::chrono::milliseconds(5);

struct Options {
  std::uint32_t domain = lauv::dds::kDefaultDomain;
  std::string profile;
  lauv::dds::SecurityFiles security;  // --security DIR's files; none: off
  std::string vehicle_file;
  lauv::foxglove::ServerOptions server;
  double duration_s = 0;
};

}  // namespace

int main(int argc, char** argv) {
  namespace cli = lauv::cli;
  namespace foxglove = lauv::foxglove;
  CLI::App app{
      "lauvsim-foxglove: the vehicles on a DDS domain, live in Foxglove (its WebSocket "
      "protocol, foxglove.websocket.v1)",
      "lauvsim-foxglove"};
  cli::use_conventions(app,
                       "0 stopped (a signal or --duration), 1 failed, 64 usage, 66 no such input "
                       "file, 69 DDS unavailable or the address cannot be listened on, 78 invalid "
                       "vehicle file");
  Options o;
  app.add_option("--domain", o.domain,
                 "DDS domain id (0..232): the daemon's, or the bridge's shore side (74)")
      ->check(cli::domain_id());
  app.add_option("--profile", o.profile,
                 "Cyclone XML profile (config/cyclonedds/shore-link.xml); \"\": loopback")
      ->check(cli::input_file("--profile", cli::EmptyValue::kMeansBuiltIn));
  cli::add_security_option(app, o.security);
  app.add_option("--address", o.server.address,
                 "IP address to listen on (127.0.0.1: this machine only; 0.0.0.0: every "
                 "interface, anyone on the network can watch)");
  app.add_option("--port", o.server.port, "TCP port (0: any free port, printed at start)")
      ->check(CLI::Range(0, 65535));
  cli::add_vehicle_file_option(app, o.vehicle_file, "--vehicle-file")
      ->description(
          "vehicle file whose hull and fins are drawn for every vehicle; default: the "
          "LAUV's, config/vehicles/lauv.yaml of the source tree (installed: "
          "<sysconfdir>/lauvsim/vehicles/lauv.yaml)");
  app.add_option("--client-queue", o.server.client_queue,
                 "messages waiting for one client before the oldest is dropped")
      ->check(CLI::Range(16, 1'000'000));
  app.add_option("--max-clients", o.server.max_clients, "clients at once; more are refused")
      ->check(CLI::Range(1, 1024));
  app.add_option("--duration", o.duration_s, "stop after this many seconds (0: until a signal)")
      ->check(cli::finite_within(0, 1e6));
  if (const std::optional<int> code = cli::parse(app, argc, argv))
    return *code;

  spdlog::set_default_logger(spdlog::stderr_color_mt("lauvsim-foxglove"));
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGTERM, SIGINT, SIGHUP})
    sigaction(s, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);  // a vanished client is a write error, not a signal

  lauv::model::VehicleParams vehicle;
  try {
    vehicle = lauv::model::load_vehicle_file(o.vehicle_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lauvsim-foxglove: %s\n", e.what());
    return cli::kExitConfig;
  }
  o.server.metadata = {{"dds_domain", std::to_string(o.domain)},
                       {"vehicle_file", o.vehicle_file},
                       {"version", LAUV_VERSION}};
  try {
    foxglove::WebSocketServer server(o.server);
    lauv::dds::DomainConfig domain;
    domain.domain_id = o.domain;
    domain.profile = o.profile;
    domain.security = o.security;
    foxglove::DdsChannels channels(domain, vehicle, server);
    // One line a script can wait for (with --port 0, the port it got).
    std::printf("lauvsim-foxglove: serving ws://%s:%u (foxglove.websocket.v1), DDS domain %u\n",
                o.server.address.c_str(), static_cast<unsigned>(server.port()),
                static_cast<unsigned>(o.domain));
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    const auto limit = std::chrono::duration<double>(o.duration_s);
    server.run(
        kPoll,
        [&] {
          const bool more = channels.poll();
          if (o.duration_s > 0 && std::chrono::steady_clock::now() - start >= limit)
            g_stop.store(true);
          return more;
        },
        g_stop);
    const foxglove::ServerCounters c = server.counters();
    spdlog::info(
        "foxglove: stopped: {} vehicles, {} samples forwarded; {} clients served, {} refused; {} "
        "messages sent, {} dropped to slow clients, {} requests refused",
        channels.vehicles(), channels.forwarded(), c.clients_total, c.clients_refused,
        c.messages_sent, c.messages_dropped, c.requests_refused);
    return cli::kExitOk;
  } catch (const lauv::dds::DdsError& e) {
    std::fprintf(stderr, "lauvsim-foxglove: %s\n", e.what());
    return cli::kExitUnavailable;
  } catch (const foxglove::ListenError& e) {
    std::fprintf(stderr, "lauvsim-foxglove: %s\n", e.what());
    return cli::kExitUnavailable;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lauvsim-foxglove: %s\n", e.what());
    return cli::kExitFailed;
  }
}
