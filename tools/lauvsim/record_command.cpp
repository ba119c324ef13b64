// `lauvsim record OUT.mcap`: records every catalogue topic of the vehicles
// on a DDS domain to an MCAP file, as `lauvsimd --record` does, but from a
// process of its own that only subscribes. So it records the real vehicle's
// drivers (which publish the same topics as the simulated ones), or a
// lauvsimd beside it, without writing anything on the domain: lauvsimd's
// check for another writer of its topics (exit 75) never sees it.
//
// The vehicles are named with --vehicle, or else discovered: the recorder
// waits (--wait) for a "<vehicle>/<stream>" publication, gives the others of
// the same start half a second to appear, and records those. Its readers are
// created once, before the first sample is taken (DdsRecorder's topics are
// fixed, and its file's channels written before any chunk), so a vehicle that
// appears later is named on stderr but not recorded. A named vehicle is
// recorded from when its writers match the readers, even one that starts
// after the recorder (the samples before that match are not delivered: the
// readers are volatile, so as not to hold the writers back).
//
// Until SIGINT or SIGTERM, or --duration; then the file is closed (summary,
// footer: `lauvsim record-info` says "closed") and the samples per topic are
// printed. Exit 0; 1 if no vehicle appeared, nothing was recorded, or the
// file could not be written to its end; 73 if it cannot be created.
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/dds/domain.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/drivers/vehicle_discovery.hpp"
#include "lauv/recording/dds_recorder.hpp"

namespace lauv::tools {
namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kPoll = std::chrono::milliseconds(50);
/// After the first vehicle is discovered, how long the others of the same
/// start (one daemon, one vehicle computer) have to appear too.
constexpr auto kSettle = std::chrono::milliseconds(500);

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}

struct RecordArgs {
  std::string file;
  std::uint32_t domain = dds::kDefaultDomain;
  std::string profile;
  dds::SecurityFiles security;
  std::vector<std::string> vehicles;
  double wait_s = 10.0;
  double duration_s = 0.0;  // 0: until a signal
};

std::string seconds_text(double s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(s < 10 ? 2 : 1) << s << " s";
  return o.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGINT, SIGTERM})
    sigaction(s, &sa, nullptr);
}

/// The output file that parse() created empty, removed when nothing was
/// recorded into it (no vehicle, a signal before the start): no file is
/// left behind that is not an MCAP recording.
void remove_if_empty(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(file, ec) && std::filesystem::file_size(file, ec) == 0)
    std::filesystem::remove(file, ec);
}

/// The vehicles found by discovery within `wait_s`; empty if none (or a
/// signal came first).
std::vector<std::string> discover(drivers::VehicleDiscovery& discovery, const RecordArgs& a) {
  std::vector<std::string> found;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(a.wait_s));
  std::cerr << "lauvsim record: waiting up to " << seconds_text(a.wait_s) << " for a vehicle on "
            << "domain " << a.domain << "\n";
  std::optional<Clock::time_point> settled;
  while (!g_stop.load()) {
    for (std::string& v : discovery.poll())
      found.push_back(std::move(v));
    const auto now = Clock::now();
    if (!found.empty() && !settled)
      settled = now + kSettle;
    if ((settled && now >= *settled) || (!settled && now >= deadline))
      break;
    std::this_thread::sleep_for(kPoll);
  }
  return g_stop.load() ? std::vector<std::string>{} : found;
}

void print_counts(const recording::DdsRecorder& recorder, const RecordArgs& a,
                  const std::vector<std::string>& vehicles, double seconds) {
  const std::vector<recording::RecordedCount> counts = recorder.counts();
  std::size_t width = 5;
  for (const recording::RecordedCount& c : counts)
    width = std::max(width, c.topic.size());
  std::cout << "# lauvsim record " << a.file << ": domain " << a.domain << ", vehicle"
            << (vehicles.size() > 1 ? "s " : " ") << joined(vehicles) << ", "
            << seconds_text(seconds) << "\n";
  std::cout << "# " << std::left << std::setw(static_cast<int>(width)) << "topic" << std::right
            << "  samples\n";
  for (const recording::RecordedCount& c : counts)
    std::cout << "  " << std::left << std::setw(static_cast<int>(width)) << c.topic << std::right
              << std::setw(9) << c.messages << "\n";
  std::cout << std::flush;  // before stderr's last line, where both go to one file
}

void run_record(const RecordArgs& a) {
  g_stop.store(false);
  install_stop_handlers();
  dds::DomainConfig domain;
  domain.domain_id = a.domain;
  domain.profile = a.profile;
  domain.security = a.security;
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<drivers::VehicleDiscovery> discovery;
  try {
    participant = std::make_unique<dds::Participant>(domain);
    discovery = std::make_unique<drivers::VehicleDiscovery>(*participant);
  } catch (...) {
    remove_if_empty(a.file);
    throw;
  }

  std::vector<std::string> vehicles = a.vehicles;
  if (vehicles.empty()) {
    vehicles = discover(*discovery, a);
    if (vehicles.empty()) {
      remove_if_empty(a.file);
      if (g_stop.load())
        return;  // stopped before anything was there to record: nothing to say
      throw CommandFailed("no vehicle publishes on domain " + std::to_string(a.domain) +
                          " within " + seconds_text(a.wait_s) +
                          " (no '<vehicle>/<device>' topic): start the drivers first, name the "
                          "vehicle with --vehicle, or wait longer with --wait");
    }
  }
  std::set<std::string> recorded_vehicles(vehicles.begin(), vehicles.end());

  const std::vector<recording::RecordedTopic> topics =
      recording::catalogue_topics(drivers::topic_catalogue(), vehicles);
  recording::DdsRecorderOptions options;
  options.profile = recording::kLauvsimProfile;
  std::unique_ptr<recording::DdsRecorder> recorder;
  try {
    recorder = std::make_unique<recording::DdsRecorder>(*participant, topics, a.file, options);
  } catch (const recording::McapError& e) {
    throw CLI::FileError(std::string("cannot record: ") + e.what(), cli::kExitCantCreate);
  }
  std::cerr << "lauvsim record: recording " << topics.size() << " topics of " << joined(vehicles)
            << " on domain " << a.domain << " to " << a.file << " until "
            << (a.duration_s > 0 ? seconds_text(a.duration_s) + " or " : std::string())
            << "SIGINT/SIGTERM\n";

  const auto started = Clock::now();
  const auto end = started + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(a.duration_s));
  while (!g_stop.load() && (a.duration_s <= 0 || Clock::now() < end)) {
    for (const std::string& v : discovery->poll())
      if (recorded_vehicles.insert(v).second)
        std::cerr << "lauvsim record: " << v << " publishes on domain " << a.domain
                  << " but is not recorded ("
                  << (a.vehicles.empty() ? "it appeared after the recording started; name it "
                                           "with --vehicle"
                                         : "not named with --vehicle")
                  << ")\n";
    if (recorder->failed())
      break;  // disk full or an I/O error: stop and say so below
    std::this_thread::sleep_for(kPoll);
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  const bool ok = recorder->stop();
  print_counts(*recorder, a, vehicles, seconds);
  if (!ok)
    throw CommandFailed("the recording could not be written to its end: " + recorder->error() +
                        " (" + std::to_string(recorder->write_failures()) +
                        " samples lost; the file is valid up to its last chunk)");
  if (recorder->total_recorded() == 0)
    throw CommandFailed("nothing was recorded: no sample of " + joined(vehicles) +
                        " arrived on domain " + std::to_string(a.domain) +
                        " (is a driver or lauvsimd publishing there, with this profile?)");
  std::cerr << "lauvsim record: " << a.file << " closed, " << recorder->total_recorded()
            << " samples in " << recorder->chunks() << " chunks\n";
}

}  // namespace

void add_record_command(CLI::App& app) {
  auto a = std::make_shared<RecordArgs>();
  CLI::App* sub = app.add_subcommand(
      "record",
      "Records the topics of the vehicles on a DDS domain (the real drivers, or a lauvsimd) to "
      "an MCAP file, as lauvsimd --record does, without writing anything there; until SIGINT, "
      "SIGTERM or --duration");
  sub->add_option("file", a->file, "The MCAP file to write (replaced if it exists)")
      ->required()
      ->check(cli::output_file("file"));
  sub->add_option("--domain", a->domain, "DDS domain id (73: lauvsimd's default)")
      ->check(cli::domain_id());
  sub->add_option("--profile", a->profile, "Cyclone XML profile; \"\": loopback")
      ->check(cli::input_file("--profile", cli::EmptyValue::kMeansBuiltIn));
  cli::add_security_option(*sub, a->security);
  sub->add_option("--vehicle", a->vehicles,
                  "Record this vehicle (repeat); none: the vehicles discovered on the domain")
      ->check(cli::vehicle_name());
  sub->add_option("--wait", a->wait_s, "Without --vehicle: how long to wait for one to appear, s")
      ->check(cli::finite_within(0.1, 86400));
  sub->add_option("--duration", a->duration_s, "Stop after this many seconds (0: at a signal)")
      ->check(cli::finite_within(0, 1e7));
  sub->callback([a] { run_record(*a); });
}

}  // namespace lauv::tools
