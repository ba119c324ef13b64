// `lauvsim fit-timing REC.mcap`: the timing of every measurement stream of a
// recording, fitted back into the device file's `timing:` keys (lauv::fit,
// docs/drivers.md "Fitting a profile from a recording"). Per topic: rate,
// phase, dropout, DDS losses and the latency distribution (hand-over −
// measurement stamp), whose histogram goes to <outdir>/<vehicle>_<topic>.latency.hist.
// stdout is a YAML fragment: the figures as '#' comment lines, then the
// `timing:` section of each device, so that it can be saved as (or pasted
// into) the vehicle's device file. Topics without a measurement stamp
// (commands, the clock, telemetry, events) are skipped with a note.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/fit/hand_over.hpp"
#include "lauv/fit/recorded_streams.hpp"
#include "lauv/fit/timing_fit.hpp"
#include "recording_input.hpp"

namespace lauv::tools {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct FitTimingArgs {
  std::string file;
  std::string outdir = ".";
  std::string vehicle;
  double period_s = 0.01;
  bool json = false;
};

/// A topic of the recording and what it is to the fit.
struct TopicRole {
  std::string vehicle, name;  // "lauv_1", "imu"
  bool device = false;        // a section of the device file
  std::string skip;           // why it is not fitted ("" if it is)
};

TopicRole role_of(const std::string& topic) {
  TopicRole r;
  if (topic == fit::kClockTopic) {
    r.skip = "the sim clock itself (it places the others' hand-over)";
    return r;
  }
  const std::size_t slash = topic.find('/');
  const dds::TopicSpec* spec =
      slash == std::string::npos ? nullptr : drivers::find_topic(topic.substr(slash + 1));
  if (spec == nullptr || !spec->per_vehicle) {
    const dds::TopicSpec* own = drivers::find_topic(topic);
    r.skip = own != nullptr ? "a simulator-wide topic without a measurement stamp"
                            : "not a lauvsim topic";
    return r;
  }
  r.vehicle = topic.substr(0, slash);
  r.name = spec->name;
  if (spec->kind != dds::StreamKind::kSensor ||
      spec->direction != dds::Direction::kDaemonPublishes) {
    r.skip = spec->direction == dds::Direction::kDaemonSubscribes
                 ? "a command to the vehicle: no measurement stamp"
                 : "events, not a periodic measurement";
    return r;
  }
  drivers::for_each_type(drivers::Devices{}, [&]<class D>(std::type_identity<D>) {
    r.device = r.device || r.name == D::name;
  });
  return r;
}

std::string ms(std::int64_t ns) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << static_cast<double>(ns) * 1e-6;
  return s.str();
}

struct FittedTopic {
  std::string topic;
  TopicRole role;
  fit::TimingFit fit;
  std::uint64_t after_last_clock = 0, unresolved = 0;
  std::string histogram;  // its path as printed
};

void run_fit_timing(const FitTimingArgs& args) {
  const recording::McapReadResult rec = read_recording_for_fit("fit-timing", args.file);
  const fit::RecordedStreams streams = fit::decode_streams(rec);
  const fit::HandOverClock clock(streams.clocks);
  const auto loop_ns = static_cast<std::int64_t>(std::llround(args.period_s * 1e9));
  if (clock.clock_count() > 0 && clock.loop_period_ns() != loop_ns)
    std::cerr << "lauvsim fit-timing: warning: the recording's loop period is "
              << ms(clock.loop_period_ns()) << " ms, --period says " << ms(loop_ns)
              << " ms: phases are in ticks of --period\n";
  if (clock.lost_clocks() > 0)
    std::cerr << "lauvsim fit-timing: warning: " << clock.lost_clocks()
              << " clock samples are missing from the recording; samples of their intervals "
                 "are left out\n";

  std::vector<FittedTopic> fitted;
  std::vector<std::pair<std::string, std::string>> skipped;
  std::set<std::string> vehicles;
  for (const fit::TopicStream& t : streams.topics) {
    TopicRole role = role_of(t.topic);
    if (role.skip.empty() && !args.vehicle.empty() && role.vehicle != args.vehicle)
      role.skip = "another vehicle than --vehicle " + args.vehicle;
    if (role.skip.empty() && t.headers.size() < 2)
      role.skip = t.headers.empty() ? "no samples" : "1 sample: too few for a rate";
    if (t.errors.count > 0)
      std::cerr << "lauvsim fit-timing: warning: " << t.topic << ": " << t.errors.count
                << " samples do not decode and are left out (first: " << t.errors.first << ")\n";
    if (!role.skip.empty()) {
      skipped.emplace_back(t.topic, role.skip);
      continue;
    }
    FittedTopic f;
    f.topic = t.topic;
    f.role = role;
    std::vector<fit::TimedSample> samples;
    samples.reserve(t.headers.size());
    for (const fit::RecordedHeader& h : t.headers) {
      fit::TimedSample s{h.sim_time_ns, h.seq, std::nullopt};
      const auto placed = clock.hand_over(h);
      if (placed.placement == fit::HandOverClock::Placement::kPlaced)
        s.hand_over_ns = placed.ns;
      else if (placed.placement == fit::HandOverClock::Placement::kAfterLastClock)
        ++f.after_last_clock;
      else
        ++f.unresolved;
      samples.push_back(s);
    }
    try {
      f.fit = fit::fit_timing(std::move(samples), loop_ns);
    } catch (const std::invalid_argument& e) {  // too few, one stamp, absurd stamps
      skipped.emplace_back(t.topic, e.what());
      continue;
    }
    vehicles.insert(role.vehicle);
    fitted.push_back(std::move(f));
  }
  if (fitted.empty())
    throw CommandFailed("'" + args.file + "' has no measurement stream to fit" +
                        (args.vehicle.empty() ? "" : " of vehicle " + args.vehicle));
  if (vehicles.size() > 1) {
    std::string names;
    for (const auto& v : vehicles)
      names += (names.empty() ? "" : ", ") + v;
    throw CommandFailed("'" + args.file + "' has the streams of vehicles " + names +
                        ": name one with --vehicle (a device file is per vehicle)");
  }

  std::error_code ec;
  fs::create_directories(args.outdir, ec);
  if (ec)
    throw CommandFailed("cannot create the folder '" + args.outdir + "': " + ec.message());
  for (FittedTopic& f : fitted) {
    const fs::path path =
        (fs::path(args.outdir) / (topic_file_stem(f.topic) + ".latency.hist")).lexically_normal();
    std::ofstream out(path);
    std::ostringstream comment;
    comment << "lauvsim fit-timing " << args.file << ": " << f.topic << ", hand-over "
            << fit::to_string(clock.basis());
    fit::write_latency_histogram(out, f.fit.latency, comment.str());
    out.close();
    if (!out)
      throw CommandFailed("cannot write '" + path.string() + "'");
    f.histogram = path.string();
  }

  const bool sim = clock.basis() != fit::HandOverBasis::kWallClock;
  std::ostringstream yaml;
  for (const FittedTopic& f : fitted)
    if (f.role.device)
      yaml << f.role.name << ":\n" << fit::timing_yaml(f.fit, 2, f.histogram, sim);

  if (args.json) {
    json topics = json::array();
    for (const FittedTopic& f : fitted) {
      const fit::LatencySummary& L = f.fit.latency;
      json t{{"topic", f.topic},
             {"vehicle", f.role.vehicle},
             {"device", f.role.device ? json(f.role.name) : json(nullptr)},
             {"received", f.fit.received},
             {"expected", f.fit.expected},
             {"period_ns", f.fit.period_ns},
             {"period_s", static_cast<double>(f.fit.period_ns) * 1e-9},
             {"rate_hz", 1e9 / static_cast<double>(f.fit.period_ns)},
             {"period_estimated", f.fit.period_estimated},
             {"phase_s", static_cast<double>(f.fit.phase_ns) * 1e-9},
             {"phase_ticks", f.fit.phase_ticks ? json(*f.fit.phase_ticks) : json(nullptr)},
             {"dropout", f.fit.dropout},
             {"transport_lost", f.fit.transport_lost},
             {"duplicates", f.fit.duplicates},
             {"after_last_clock", f.after_last_clock},
             {"unresolved", f.unresolved},
             {"latency",
              {{"count", L.count},
               {"negative", L.negative},
               {"min_s", static_cast<double>(L.min_ns) * 1e-9},
               {"p50_s", static_cast<double>(L.p50_ns) * 1e-9},
               {"p99_s", static_cast<double>(L.p99_ns) * 1e-9},
               {"max_s", static_cast<double>(L.max_ns) * 1e-9},
               {"latency_s", static_cast<double>(L.base_us) * 1e-6},
               {"histogram_file", f.histogram}}}};
      topics.push_back(t);
    }
    json skips = json::array();
    for (const auto& [topic, why] : skipped)
      skips.push_back({{"topic", topic}, {"reason", why}});
    std::cout << json{{"file", args.file},
                      {"status", recording::to_string(rec.status)},
                      {"hand_over",
                       {{"basis", fit::to_string(clock.basis())},
                        {"mode", clock.clock_count() > 0 ? fit::to_string(clock.mode()) : ""},
                        {"resolution_s", static_cast<double>(clock.resolution_ns()) * 1e-9},
                        {"clock_samples", clock.clock_count()},
                        {"lost_clocks", clock.lost_clocks()}}},
                      {"vehicle", *vehicles.begin()},
                      {"topics", topics},
                      {"skipped", skips},
                      {"yaml", yaml.str()}}
                     .dump(2)
              << "\n";
    return;
  }

  std::cout << "# lauvsim fit-timing " << args.file << ": vehicle " << *vehicles.begin() << ", "
            << rec.message_count << " messages"
            << (rec.status == recording::McapStatus::kClosed ? "" : " (its valid part)") << "\n";
  std::cout << "# hand-over: " << fit::to_string(clock.basis());
  if (clock.basis() == fit::HandOverBasis::kAtMarks)
    std::cout << ", resolution " << ms(clock.resolution_ns())
              << " ms (the clock period: a latency of whole periods is exact, another is rounded "
                 "up to the next mark)";
  std::cout << "\n";
  std::cout << "# " << std::left << std::setw(24) << "topic" << std::right << std::setw(8)
            << "samples" << std::setw(12) << "rate Hz" << std::setw(7) << "phase" << std::setw(9)
            << "dropout" << std::setw(6) << "lost"
            << "  latency ms: min p50 p99 max\n";
  for (const FittedTopic& f : fitted) {
    const fit::TimingFit& t = f.fit;
    std::ostringstream rate, dropout;
    rate << std::setprecision(6) << 1e9 / static_cast<double>(t.period_ns)
         << (t.period_estimated ? "~" : "");
    dropout << std::fixed << std::setprecision(4) << t.dropout;
    std::cout << "# " << std::left << std::setw(24) << f.topic << std::right << std::setw(8)
              << t.received << std::setw(12) << rate.str() << std::setw(7)
              << (t.phase_ticks ? std::to_string(*t.phase_ticks) : "-") << std::setw(9)
              << dropout.str() << std::setw(6) << t.transport_lost << "  ";
    if (t.latency.count > 0)
      std::cout << ms(t.latency.min_ns) << " " << ms(t.latency.p50_ns) << " "
                << ms(t.latency.p99_ns) << " " << ms(t.latency.max_ns);
    else
      std::cout << "(none placed)";
    if (!f.role.device)
      std::cout << "  (not a device of the device file)";
    std::cout << "\n";
    if (t.stamps < t.received - t.duplicates)
      std::cout << "#   " << t.stamps << " samples of several messages each (one stamp: a report, "
                << "as the LBL's): the dropout counts samples; an LBL's stamp is the ping plus "
                << "its listening window, so its phase includes the window\n";
    if (f.after_last_clock + f.unresolved + t.latency.negative > 0)
      std::cout << "#   " << f.after_last_clock << " written after the last clock sample, "
                << f.unresolved << " in an interval without its clock sample, "
                << t.latency.negative << " handed over before their stamp: not in the latency\n";
  }
  for (const auto& [topic, why] : skipped)
    std::cout << "# skipped " << topic << ": " << why << "\n";
  std::cout << "# the timing: sections of the device file (histograms relative to the device "
               "file's folder)\n"
            << yaml.str();
}

}  // namespace

void add_fit_timing_command(CLI::App& app) {
  auto args = std::make_shared<FitTimingArgs>();
  CLI::App* sub = app.add_subcommand(
      "fit-timing",
      "Rate, phase, dropout and latency distribution of every measurement stream of a recording, "
      "as the device file's timing: sections and latency histogram files");
  sub->add_option("file", args->file, "The recording (FILE.mcap)")
      ->required()
      ->check(lauv::cli::input_file("FILE"));
  sub->add_option("--outdir", args->outdir,
                  "Folder for the <vehicle>_<topic>.latency.hist files (created)");
  sub->add_option("--vehicle", args->vehicle,
                  "The vehicle whose streams to fit (default: the only one)")
      ->check(lauv::cli::vehicle_name());
  sub->add_option("--period", args->period_s, "The loop's tick period, s (phases are in its ticks)")
      ->check(lauv::cli::finite_within(1e-6, 10.0));
  sub->add_flag("--json", args->json, "Print the result as JSON");
  sub->callback([args] { run_fit_timing(*args); });
}

}  // namespace lauv::tools
