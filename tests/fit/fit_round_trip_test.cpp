// Issue 17's round trip: lauvsimd records a fast run of a device file with a
// known histogram jitter and IMU noise, `lauvsim fit-timing` and `lauvsim
// fit-noise` fit it back, and the fit must give what the file said:
// - the rate and phase exactly;
// - the latency distribution: the two-sample Kolmogorov-Smirnov statistic D
//   between the fitted histogram (n samples) and the configured one (read
//   as the m samples of a measurement, as a cyclictest histogram is) below
//   the α = 0.001 critical value c·√((n + m)/(n m)), c = √(−ln(α/2)/2) =
//   1.9495 (asymptotic; for discrete distributions the test is conservative);
// - the dropout within 4 binomial standard deviations of the configured one;
// - the white noise density of gyro and accelerometer within 10 %;
// - and the printed YAML loads as a device file (drivers::load_device_profile).
//
// Why the timing is recoverable exactly: in fast mode a sample leaves at the
// first clock mark at or after its release (sample_publisher.cpp), and the
// clock is published every tick (dds.clock_rate_hz: 100), so a latency of
// whole 10 ms ticks is handed over at exactly stamp + latency. The histogram
// bins are therefore multiples of 10 ms, and each device's spread (IMU 10 ms,
// depth 80 ms) is below its period (20 ms, 100 ms): a sample can never be
// released before the previous one, so the device FIFO never holds one back
// and changes no latency.
//
// The vehicle is static: the LAUV with its buoyancy set to its weight
// (neutral), level, at rest at 0.5 m, no current, no commands; the trace
// checks that the truth does not move, so the IMU reads only its noise.
// DDS: loopback profile (the daemon's built-in), domain 232. The run is paced
// at 200× real time (3 s) rather than as fast as possible, so that the
// best-effort recorder is not flooded; a sample DDS loses anyway is counted
// apart (seq gaps) and changes neither the dropout nor the latency fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "lauv/drivers/device_profile.hpp"
#include "lauv/drivers/timing_model.hpp"
#include "run_command.hpp"
#include "test_dir.hpp"

namespace lauv::fit {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace test_support;

constexpr int kDomain = 232;
constexpr double kGyroWhite = 0.00044, kGyroWalk = 3.9e-6;
constexpr double kAccelWhite = 0.0049, kAccelWalk = 4e-5;
constexpr double kDepthDropout = 0.05;
constexpr double kImuRate = 50.0;

// The IMU (50 Hz) and the depth sensor (10 Hz, from tick 1); no serial links
// (their wire time would forbid latency_s 0), no turn-on bias.
const char* const kDevices =
    "imu:\n"
    "  timing:\n"
    "    rate_hz: 50\n"
    "    latency_s: 0.0\n"
    "    jitter: histogram\n"
    "    histogram: imu_latency.hist\n"
    "  gyro:\n"
    "    white_sigma: 0.00044\n"
    "    bias_walk_sigma: 0.0000039\n"
    "  accelerometer:\n"
    "    white_sigma: 0.0049\n"
    "    bias_walk_sigma: 0.00004\n"
    "depth:\n"
    "  timing:\n"
    "    rate_hz: 10\n"
    "    phase_ticks: 1\n"
    "    latency_s: 0.0\n"
    "    jitter: histogram\n"
    "    histogram: depth_latency.hist\n"
    "    dropout: 0.05\n"
    "  pressure:\n"
    "    white_sigma: 20.0\n";
const char* const kImuHistogram = "# the IMU's latency, us\n10000 6000\n20000 4000\n";
const char* const kDepthHistogram =
    "# the depth sensor's latency, us\n"
    "10000 500\n20000 2000\n30000 4000\n40000 2000\n60000 1000\n90000 500\n";

using test_support::CommandOutput;
using test_support::run_command;

/// Latency (s) → count, a distribution's points with `offset_s` added.
std::map<double, double> points(const drivers::LatencyDistribution& d, double offset_s) {
  std::map<double, double> p;
  std::uint64_t previous = 0;
  for (std::size_t i = 0; i < d.latency_s.size(); ++i) {
    // Rounded to the µs so the same latency from both files is one point.
    p[std::round((d.latency_s[i] + offset_s) * 1e6) * 1e-6] +=
        static_cast<double>(d.cumulative[i] - previous);
    previous = d.cumulative[i];
  }
  return p;
}

/// The two-sample KS statistic: max |F1 − F2| over the union of the points.
double ks_statistic(const std::map<double, double>& a, const std::map<double, double>& b, double na,
                    double nb) {
  std::map<double, std::pair<double, double>> both;
  for (const auto& [x, n] : a)
    both[x].first += n;
  for (const auto& [x, n] : b)
    both[x].second += n;
  double fa = 0, fb = 0, d = 0;
  for (const auto& [x, n] : both) {
    fa += n.first / na;
    fb += n.second / nb;
    d = std::max(d, std::abs(fa - fb));
  }
  return d;
}

/// The lines of `yaml` after its first line "imu:", for merging under another "imu:".
std::string imu_body(const std::string& yaml) {
  const std::size_t at = yaml.find("\nimu:\n");
  return at == std::string::npos ? "" : yaml.substr(at + 6);
}

TEST(FitRoundTrip, A600sFastRunIsFittedBackToItsDeviceFile) {
  const auto started = std::chrono::steady_clock::now();
  TestDir dir;
  dir.write("imu_latency.hist", kImuHistogram);
  dir.write("depth_latency.hist", kDepthHistogram);
  const fs::path devices = dir.write("devices.yaml", kDevices);
  const fs::path vehicle =
      dir.write("vehicle.yaml", replace_once(read_text(kVehicleFile), "buoyancy: 177.58",
                                             "buoyancy: 176.58"));  // = weight: neutral
  std::string config = with_dds(fast_config_text(), kDomain);
  config =
      replace_once(config, "vehicle_file: " + kVehicleFile, "vehicle_file: " + vehicle.string());
  config = replace_once(config, "devices: " + kDeviceFile, "devices: " + devices.string());
  config = set_key(config, "  clock_rate_hz:", "100");
  const fs::path config_file = dir.write("lauvsimd.yaml", config);
  const fs::path mcap = dir / "run.mcap", trace = dir / "trace.csv";
  const RunResult r =
      run_lauvsimd(dir.path(), {"--config", config_file.string(), "--duration", "600", "--speed",
                                "200", "--record", mcap.string(), "--trace", trace.string()});
  ASSERT_TRUE(r.status.exited && r.status.code == 0) << r.status.describe() << "\n" << r.err;

  // The truth does not move: every position, attitude and velocity column
  // of the trace stays where it started.
  {
    std::ifstream in(trace);
    std::string line;
    std::getline(in, line);
    std::vector<double> first;
    double largest = 0;
    int rows = 0;
    while (std::getline(in, line)) {
      std::stringstream s(line);
      std::string cell;
      std::vector<double> v;
      for (int column = 0; std::getline(s, cell, ','); ++column)
        if (column >= 3 && column <= 14)  // x y z φ θ ψ u v w p q r
          v.push_back(std::stod(cell));
      if (first.empty())
        first = v;
      for (std::size_t i = 0; i < v.size(); ++i)
        largest = std::max(largest, std::abs(v[i] - first[i]));
      ++rows;
    }
    EXPECT_EQ(rows, 60000);
    EXPECT_LT(largest, 1e-9) << "the vehicle moves: the IMU would read more than its noise";
  }

  const std::string lauvsim = LAUVSIM_EXE;
  const std::string in_dir = "cd '" + dir.path().string() + "' && '" + lauvsim + "' ";
  const CommandOutput timing_json = run_command(in_dir + "fit-timing run.mcap --outdir fit --json");
  ASSERT_EQ(timing_json.exit_code, 0) << timing_json.out;
  const json t = json::parse(timing_json.out);
  EXPECT_EQ(t["hand_over"]["resolution_s"].get<double>(), 0.01);
  const CommandOutput timing_yaml =
      run_command(in_dir + "fit-timing run.mcap --outdir fit 2>&1 >timing.yaml");
  ASSERT_EQ(timing_yaml.exit_code, 0) << timing_yaml.out;

  struct Expected {
    const char* topic;
    std::int64_t period_ns, phase_ticks;
    const char* configured_histogram;
    double dropout;
  };
  for (const Expected& e :
       {Expected{"lauv_1/imu", 20'000'000, 0, "imu_latency.hist", 0.0},
        Expected{"lauv_1/depth", 100'000'000, 1, "depth_latency.hist", kDepthDropout}}) {
    const json* f = nullptr;
    for (const json& topic : t["topics"])
      if (topic["topic"] == e.topic)
        f = &topic;
    ASSERT_NE(f, nullptr) << e.topic << " not fitted:\n" << timing_json.out;
    EXPECT_EQ((*f)["period_ns"].get<std::int64_t>(), e.period_ns) << e.topic;
    EXPECT_FALSE((*f)["period_estimated"].get<bool>()) << e.topic;
    EXPECT_EQ((*f)["phase_ticks"].get<std::int64_t>(), e.phase_ticks) << e.topic;
    const double expected = (*f)["expected"].get<double>();
    const double dropout = (*f)["dropout"].get<double>();
    const double dropout_bound = 4.0 * std::sqrt(e.dropout * (1 - e.dropout) / expected);
    if (e.dropout == 0.0)
      EXPECT_EQ(dropout, 0.0) << e.topic;
    else
      EXPECT_NEAR(dropout, e.dropout, dropout_bound) << e.topic;

    // The fitted distribution is latency_s + the histogram file's bins.
    const auto fitted = drivers::load_latency_distribution(
        dir / (*f)["latency"]["histogram_file"].get<std::string>());
    const auto configured = drivers::load_latency_distribution(dir / e.configured_histogram);
    const double n = static_cast<double>(fitted.total()),
                 m = static_cast<double>(configured.total());
    const double d = ks_statistic(points(fitted, (*f)["latency"]["latency_s"].get<double>()),
                                  points(configured, 0.0), n, m);
    const double bound = 1.9495 * std::sqrt((n + m) / (n * m));
    EXPECT_LT(d, bound) << e.topic;
    EXPECT_EQ(fitted.total(), (*f)["latency"]["count"].get<std::uint64_t>()) << e.topic;
    std::cout << "round trip " << e.topic << ": period " << (*f)["period_ns"] << " ns, phase "
              << (*f)["phase_ticks"] << " ticks, KS D " << d << " < " << bound << " (n " << n
              << ", m " << m << "), dropout " << dropout << " (configured " << e.dropout
              << ", bound ±" << dropout_bound << "; " << (*f)["received"] << " of " << expected
              << " expected, " << (*f)["transport_lost"] << " lost by DDS)\n";
  }

  const CommandOutput noise_json =
      run_command(in_dir + "fit-noise run.mcap --topic lauv_1/imu --skip 10 --outdir fit --json");
  ASSERT_EQ(noise_json.exit_code, 0) << noise_json.out;
  const json noise = json::parse(noise_json.out);
  EXPECT_EQ(noise["rate_hz"].get<double>(), kImuRate);
  struct Sensor {
    const char* key;
    double white_sigma, walk;
  };
  for (const Sensor& s :
       {Sensor{"gyro", kGyroWhite, kGyroWalk}, Sensor{"accelerometer", kAccelWhite, kAccelWalk}}) {
    const json& p = noise["profile"][s.key];
    const double density = s.white_sigma / std::sqrt(kImuRate);
    const double fitted = p["white_density"].get<double>();
    EXPECT_NEAR(fitted / density, 1.0, 0.10) << s.key;
    EXPECT_NEAR(p["white_sigma"].get<double>() / s.white_sigma, 1.0, 0.10) << s.key;
    // The random walk has few independent long clusters in 590 s: loose.
    EXPECT_NEAR(p["bias_walk_sigma"].get<double>() / s.walk, 1.0, 0.5) << s.key;
    std::cout << "round trip " << s.key << ": white density " << fitted << " (configured "
              << density << ", " << 100 * (fitted / density - 1) << " %), white_sigma "
              << p["white_sigma"] << ", bias_walk_sigma " << p["bias_walk_sigma"] << " (configured "
              << s.walk << ", " << 100 * (p["bias_walk_sigma"].get<double>() / s.walk - 1)
              << " %)\n";
  }
  EXPECT_TRUE(fs::exists(dir / "fit/lauv_1_imu.allan.svg"));
  EXPECT_TRUE(fs::exists(dir / "fit/lauv_1_imu.allan.csv"));

  // The printed YAML is a device file: as printed, and with fit-noise's
  // keys merged into its imu section.
  const drivers::DeviceProfile alone = drivers::load_device_profile(dir / "timing.yaml");
  ASSERT_TRUE(alone.sensor<drivers::devices::Imu>().has_value());
  EXPECT_EQ(alone.sensor<drivers::devices::Imu>()->timing.rate_hz, 50.0);
  EXPECT_EQ(alone.sensor<drivers::devices::Depth>()->timing.phase_ticks, 1);
  EXPECT_EQ(alone.sensor<drivers::devices::Depth>()->timing.jitter,
            drivers::JitterKind::kHistogram);
  const CommandOutput noise_yaml =
      run_command(in_dir + "fit-noise run.mcap --topic lauv_1/imu --skip 10 --outdir fit");
  ASSERT_EQ(noise_yaml.exit_code, 0) << noise_yaml.out;
  std::string merged = read_text(dir / "timing.yaml");
  merged = replace_once(merged, "\nimu:\n", "\nimu:\n" + imu_body(noise_yaml.out));
  const drivers::DeviceProfile both =
      drivers::load_device_profile(dir.write("fitted.yaml", merged));
  const auto& imu = both.sensor<drivers::devices::Imu>();
  ASSERT_TRUE(imu.has_value());
  EXPECT_NEAR(imu->gyro.white_sigma / kGyroWhite, 1.0, 0.10);
  EXPECT_NEAR(imu->accelerometer.white_sigma / kAccelWhite, 1.0, 0.10);
  EXPECT_EQ(imu->timing.histogram.total(),
            alone.sensor<drivers::devices::Imu>()->timing.histogram.total());
  std::cout << "round trip: "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
            << " s of wall time\n";
}

}  // namespace
}  // namespace lauv::fit
