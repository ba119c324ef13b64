// `lauvsim fit-noise REC.mcap --topic <vehicle>/imu`: the Allan deviation of
// a static IMU recording per axis of the gyro and the accelerometer, and the
// noise terms fitted to it (lauv::fit, allan_deviation.hpp): white noise
// density N, bias instability B and rate random walk K, in density units
// and as the device file's noise keys (white_sigma = N·√(sample rate), the
// σ the simulator draws per sample; bias_walk_sigma = K; B as a comment, the
// simulator has no flicker term). stdout is a YAML fragment (figures as '#'
// comments); the Allan table goes to <outdir>/<vehicle>_<topic>.allan.csv and
// the log-log figure to .allan.svg beside it.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/fit/allan_deviation.hpp"
#include "lauv/fit/loglog_svg.hpp"
#include "lauv/fit/recorded_streams.hpp"
#include "lauv/fit/timing_fit.hpp"
#include "recording_input.hpp"

namespace lauv::tools {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kImuType = "lauv::msg::Imu";
constexpr std::size_t kMinSamples = 64;  // six octaves of τ

struct FitNoiseArgs {
  std::string file, topic, outdir = ".";
  double skip_s = 0.0;
  bool json = false;
};

struct Axis {
  const char* name;  // "gyro x"
  int sensor;        // 0 gyro, 1 accelerometer
  int index;
};
constexpr std::array<Axis, 6> kAxes{{{"gyro x", 0, 0},
                                     {"gyro y", 0, 1},
                                     {"gyro z", 0, 2},
                                     {"accel x", 1, 0},
                                     {"accel y", 1, 1},
                                     {"accel z", 1, 2}}};
constexpr std::array<const char*, 2> kSensorKey{"gyro", "accelerometer"};
constexpr std::array<const char*, 2> kUnit{"rad/s", "m/s^2"};
constexpr std::array<const char*, 6> kColours{"#1f77b4", "#2ca02c", "#17becf",
                                              "#d62728", "#ff7f0e", "#9467bd"};

std::string num(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

struct AxisFit {
  std::vector<fit::AllanPoint> points;
  fit::NoiseTerms terms, lines;
};

void run_fit_noise(const FitNoiseArgs& args) {
  const recording::McapReadResult rec = read_recording_for_fit("fit-noise", args.file);
  const recording::McapChannelInfo* channel = nullptr;
  std::string topics;
  for (const auto& c : rec.channels) {
    topics += (topics.empty() ? "" : ", ") + c.topic;
    if (c.topic == args.topic)
      channel = &c;
  }
  if (channel == nullptr)
    throw CommandFailed("'" + args.file + "' has no topic '" + args.topic +
                        "' (its topics: " + (topics.empty() ? "none" : topics) + ")");
  const recording::McapSchemaInfo* schema = rec.schema(channel->schema_id);
  if (schema == nullptr || schema->name != kImuType)
    throw CommandFailed("topic '" + args.topic + "' is a " +
                        (schema != nullptr ? schema->name : std::string("(no schema)")) +
                        ", not a " + kImuType);
  fit::DecodeErrors errors;
  std::vector<fit::RecordedImu> imu = fit::decode_imu_topic(rec, args.topic, errors);
  if (errors.count > 0)
    std::cerr << "lauvsim fit-noise: warning: " << errors.count
              << " samples do not decode and are left out (first: " << errors.first << ")\n";
  std::stable_sort(imu.begin(), imu.end(), [](const auto& a, const auto& b) {
    return a.header.sim_time_ns < b.header.sim_time_ns;
  });
  if (imu.size() < 2)
    throw CommandFailed("topic '" + args.topic + "' has " + std::to_string(imu.size()) +
                        " samples: too few for an Allan deviation (at least " +
                        std::to_string(kMinSamples) + ")");

  // The sample interval, from the stamps as fit-timing finds the rate.
  std::vector<fit::TimedSample> stamps;
  for (const auto& m : imu)
    stamps.push_back({m.header.sim_time_ns, m.header.seq, std::nullopt});
  const fit::TimingFit timing = fit::fit_timing(stamps, 1);
  const double tau0 = static_cast<double>(timing.period_ns) * 1e-9;

  const std::int64_t start =
      imu.front().header.sim_time_ns + static_cast<std::int64_t>(std::llround(args.skip_s * 1e9));
  std::array<std::vector<double>, 6> series;
  std::uint64_t skipped_nan = 0, used = 0, gaps = 0;
  std::int64_t previous = -1, first_used = 0, last_used = 0;
  for (const auto& m : imu) {
    if (m.header.sim_time_ns < start)
      continue;
    std::array<double, 6> v{};
    bool finite = true;
    for (std::size_t a = 0; a < kAxes.size(); ++a) {
      v[a] = kAxes[a].sensor == 0 ? m.angular_velocity[static_cast<std::size_t>(kAxes[a].index)]
                                  : m.specific_force[static_cast<std::size_t>(kAxes[a].index)];
      finite = finite && std::isfinite(v[a]);
    }
    if (!finite) {
      ++skipped_nan;
      continue;
    }
    if (previous >= 0 && m.header.sim_time_ns - previous > timing.period_ns)
      ++gaps;
    if (used == 0)
      first_used = m.header.sim_time_ns;
    last_used = previous = m.header.sim_time_ns;
    for (std::size_t a = 0; a < kAxes.size(); ++a)
      series[a].push_back(v[a]);
    ++used;
  }
  if (skipped_nan > 0)
    std::cerr << "lauvsim fit-noise: warning: " << skipped_nan
              << " samples with a NaN or infinite gyro or accelerometer value are skipped\n";
  if (gaps > 0)
    std::cerr << "lauvsim fit-noise: warning: " << gaps
              << " gaps in the stamps (lost samples) are bridged: the series is taken as "
                 "evenly sampled\n";
  if (used < kMinSamples)
    throw CommandFailed("topic '" + args.topic + "' has " + std::to_string(used) +
                        " usable samples after --skip " + num(args.skip_s, 9) +
                        ": too few for an Allan deviation (at least " +
                        std::to_string(kMinSamples) + ")");

  std::array<AxisFit, 6> fits;
  for (std::size_t a = 0; a < kAxes.size(); ++a) {
    fits[a].points = fit::allan_deviation(series[a], tau0);
    fits[a].terms = fit::fit_noise_terms(fits[a].points);
    fits[a].lines = fit::read_slope_lines(fits[a].points);
  }
  // One profile per sensor (the device file's keys are per axis alike): the
  // RMS of the three axes' terms, i.e. the mean of their variances.
  std::array<fit::NoiseTerms, 2> sensor{};
  for (int s = 0; s < 2; ++s) {
    double n2 = 0, b2 = 0, k2 = 0;
    for (std::size_t a = 0; a < kAxes.size(); ++a)
      if (kAxes[a].sensor == s) {
        n2 += fits[a].terms.white * fits[a].terms.white / 3;
        b2 += fits[a].terms.bias_instability * fits[a].terms.bias_instability / 3;
        k2 += fits[a].terms.random_walk * fits[a].terms.random_walk / 3;
      }
    sensor[static_cast<std::size_t>(s)] = {std::sqrt(n2), std::sqrt(b2), std::sqrt(k2)};
  }
  const double rate_hz = 1.0 / tau0;

  std::error_code ec;
  fs::create_directories(args.outdir, ec);
  if (ec)
    throw CommandFailed("cannot create the folder '" + args.outdir + "': " + ec.message());
  const fs::path stem = (fs::path(args.outdir) / topic_file_stem(args.topic)).lexically_normal();
  const std::string csv_path = stem.string() + ".allan.csv",
                    svg_path = stem.string() + ".allan.svg";
  {
    std::ofstream csv(csv_path);
    csv << "# Allan deviation of " << args.topic << " in " << args.file
        << ": overlapping, octave-spaced; gyro rad/s, accel m/s^2\n";
    csv << "tau_s,cluster,dof";
    for (const Axis& a : kAxes)
      csv << "," << std::string(a.name).replace(std::string(a.name).find(' '), 1, "_");
    csv << "\n" << std::setprecision(10);
    for (std::size_t i = 0; i < fits[0].points.size(); ++i) {
      csv << fits[0].points[i].tau_s << "," << fits[0].points[i].cluster << ","
          << fits[0].points[i].dof;
      for (const AxisFit& f : fits)
        csv << "," << f.points[i].adev;
      csv << "\n";
    }
    if (!csv)
      throw CommandFailed("cannot write '" + csv_path + "'");
  }
  {
    std::vector<fit::LogLogSeries> plot;
    for (std::size_t a = 0; a < kAxes.size(); ++a) {
      fit::LogLogSeries s{
          std::string(kAxes[a].name) + " (" + kUnit[kAxes[a].sensor] + ")", kColours[a], false, {}};
      for (const auto& p : fits[a].points)
        s.points.emplace_back(p.tau_s, p.adev);
      plot.push_back(std::move(s));
    }
    for (int s = 0; s < 2; ++s) {
      fit::LogLogSeries line{std::string(kSensorKey[static_cast<std::size_t>(s)]) + " fit",
                             s == 0 ? "#000000" : "#7f7f7f",
                             true,
                             {}};
      for (const auto& p : fits[0].points)
        line.points.emplace_back(
            p.tau_s, std::sqrt(fit::model_avar(sensor[static_cast<std::size_t>(s)], p.tau_s)));
      plot.push_back(std::move(line));
    }
    std::ofstream svg(svg_path);
    svg << fit::loglog_svg("Allan deviation of " + args.topic, "tau (s)", "Allan deviation", plot);
    if (!svg)
      throw CommandFailed("cannot write '" + svg_path + "'");
  }

  const double span_s = static_cast<double>(last_used - first_used) * 1e-9;
  if (args.json) {
    json axes = json::object();
    for (std::size_t a = 0; a < kAxes.size(); ++a)
      axes[kAxes[a].name] = {{"white_density", fits[a].terms.white},
                             {"bias_instability", fits[a].terms.bias_instability},
                             {"random_walk", fits[a].terms.random_walk},
                             {"slope_lines",
                              {{"white_density", fits[a].lines.white},
                               {"bias_instability", fits[a].lines.bias_instability},
                               {"random_walk", fits[a].lines.random_walk}}}};
    json sensors = json::object();
    for (std::size_t s = 0; s < 2; ++s)
      sensors[kSensorKey[s]] = {{"white_density", sensor[s].white},
                                {"bias_instability", sensor[s].bias_instability},
                                {"random_walk", sensor[s].random_walk},
                                {"white_sigma", sensor[s].white * std::sqrt(rate_hz)},
                                {"bias_walk_sigma", sensor[s].random_walk}};
    std::cout << json{{"file", args.file},  {"topic", args.topic}, {"samples", used},
                      {"rate_hz", rate_hz}, {"span_s", span_s},    {"skipped_nan", skipped_nan},
                      {"gaps", gaps},       {"axes", axes},        {"profile", sensors},
                      {"csv", csv_path},    {"svg", svg_path}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << "# lauvsim fit-noise " << args.file << " --topic " << args.topic << ": " << used
            << " samples at " << num(rate_hz, 6) << " Hz over " << num(span_s, 6) << " s";
  if (args.skip_s > 0)
    std::cout << " (the first " << num(args.skip_s) << " s skipped)";
  std::cout << "\n# Allan deviation: overlapping, tau = " << num(fits[0].points.front().tau_s)
            << " .. " << num(fits[0].points.back().tau_s)
            << " s in octaves; terms by weighted least squares of\n"
               "#   AVAR(tau) = N^2/tau + (2 ln2/pi) B^2 + K^2 tau/3  (slope lines: N at 1 s, "
               "B = min/0.664, K at 3 s)\n";
  std::cout << "# " << std::left << std::setw(17) << "axis" << std::setw(12) << "N /sqrt(Hz)"
            << std::setw(12) << "B" << std::setw(12) << "K /sqrt(s)"
            << "| lines: N, B, K\n";
  for (std::size_t a = 0; a < kAxes.size(); ++a)
    std::cout << "# " << std::left << std::setw(17)
              << (std::string(kAxes[a].name) + " (" + kUnit[kAxes[a].sensor] + ")") << std::setw(12)
              << num(fits[a].terms.white) << std::setw(12) << num(fits[a].terms.bias_instability)
              << std::setw(12) << num(fits[a].terms.random_walk) << "| " << num(fits[a].lines.white)
              << ", " << num(fits[a].lines.bias_instability) << ", "
              << num(fits[a].lines.random_walk) << "\n";
  std::cout << "# table " << csv_path << ", figure " << svg_path << "\n";
  std::cout << "# the noise keys of the device file (per axis: the RMS of the three axes)\n";
  std::cout << "imu:\n";
  for (std::size_t s = 0; s < 2; ++s) {
    const fit::NoiseTerms& t = sensor[s];
    std::cout << "  " << kSensorKey[s] << ":\n"
              << "    white_sigma: " << num(t.white * std::sqrt(rate_hz), 4)
              << "  # N = " << num(t.white) << " " << kUnit[s] << "/sqrt(Hz) x sqrt("
              << num(rate_hz, 6) << " Hz)\n"
              << "    bias_walk_sigma: " << num(t.random_walk, 4) << "  # K, " << kUnit[s]
              << "/sqrt(s)\n"
              << "    # bias instability B = " << num(t.bias_instability) << " " << kUnit[s]
              << ": the simulator has no flicker term\n";
  }
}

}  // namespace

void add_fit_noise_command(CLI::App& app) {
  auto args = std::make_shared<FitNoiseArgs>();
  CLI::App* sub = app.add_subcommand(
      "fit-noise",
      "Allan deviation of a static IMU recording and its noise terms (white noise density, bias "
      "instability, random walk) as the device file's noise keys, with a log-log figure");
  sub->add_option("file", args->file, "The recording (FILE.mcap)")
      ->required()
      ->check(lauv::cli::input_file("FILE"));
  sub->add_option("--topic", args->topic, "The IMU topic (<vehicle>/imu)")->required();
  sub->add_option("--skip", args->skip_s, "Seconds at the start to leave out")
      ->check(lauv::cli::finite_within(0.0, 1e7));
  sub->add_option("--outdir", args->outdir,
                  "Folder for the .allan.csv table and .allan.svg figure (created)");
  sub->add_flag("--json", args->json, "Print the result as JSON");
  sub->callback([args] { run_fit_noise(*args); });
}

}  // namespace lauv::tools
