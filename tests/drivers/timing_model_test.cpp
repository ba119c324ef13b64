// The timing model: the schedule in whole ticks, the latency distributions
// (moments from their textbook formulas), the histogram read from a file,
// dropouts and the FIFO order of a device's releases.
#include "lauv/drivers/timing_model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "lauv/model/yaml_reader.hpp"

namespace lauv::drivers {
namespace {

namespace fs = std::filesystem;
using model::ConfigFileError;
using model::RandomStream;

constexpr std::int64_t kTick = 10'000'000;

struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x)
    m.mean += v;
  m.mean /= static_cast<double>(x.size());
  for (double v : x)
    m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= static_cast<double>(x.size() - 1);
  return m;
}

// Latencies (s) of n samples taken 1 s apart (so that FIFO never holds one back).
std::vector<double> latencies(const TimingProfile& p, int n, std::uint64_t seed = 1) {
  TimingModel t(p, kTick);
  RandomStream r(seed);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    const std::int64_t at = std::int64_t{1'000'000'000} * i;
    const auto rel = t.draw_release(at, r);
    if (!rel.dropped)
      out.push_back(static_cast<double>(rel.release_ns - at) * 1e-9);
  }
  return out;
}

TEST(TimingModel, ARateThatIsNotWholeTicksIsAProgrammingError) {
  // The device file's validation refuses such a rate at its key
  // (device_profile_test); a profile that reaches the model unvalidated is a bug.
  TimingProfile p;
  p.rate_hz = 3.0;
  EXPECT_THROW(TimingModel(p, kTick), std::invalid_argument);
  p.rate_hz = 50.0;
  EXPECT_EQ(TimingModel(p, kTick).period_ticks(), 2);
}

TEST(TimingModel, DueEveryPeriodFromThePhase) {
  TimingProfile p;
  p.rate_hz = 20.0;  // every 5 ticks
  p.phase_ticks = 3;
  const TimingModel t(p, kTick);
  EXPECT_EQ(t.period_ticks(), 5);
  EXPECT_DOUBLE_EQ(t.rate_hz(), 20.0);
  int count = 0;
  for (std::int64_t tick = 0; tick < 1000; ++tick) {
    const bool expected = tick >= 3 && (tick - 3) % 5 == 0;
    EXPECT_EQ(t.due(tick), expected) << tick;
    count += t.due(tick) ? 1 : 0;
  }
  EXPECT_EQ(count, 200);  // ticks 3, 8, ..., 998
}

TEST(TimingModel, ConstantLatencyWithoutJitter) {
  TimingProfile p;
  p.latency_s = 0.0042;
  for (double l : latencies(p, 100))
    EXPECT_NEAR(l, 0.0042, 1e-12);
}

TEST(TimingModel, NormalJitterHasItsMeanAndSigma) {
  TimingProfile p;
  p.latency_s = 0.010;
  p.jitter = JitterKind::kNormal;
  p.jitter_s = 0.002;  // 5 σ above zero: the truncation removes ~3e-7 of the mass
  const int n = 100000;
  const Moments m = moments(latencies(p, n));
  EXPECT_NEAR(m.mean, 0.010, 5.0 * 0.002 / std::sqrt(n));
  EXPECT_NEAR(m.variance, 4e-6, 5.0 * 4e-6 * std::sqrt(2.0 / (n - 1)));
}

// Zero constant part: the total latency is a half-normal, mean σ √(2/π),
// variance σ² (1 − 2/π).
TEST(TimingModel, NormalJitterIsTruncatedAtZero) {
  TimingProfile p;
  p.jitter = JitterKind::kNormal;
  p.jitter_s = 0.001;
  const int n = 100000;
  const std::vector<double> l = latencies(p, n);
  for (double v : l)
    ASSERT_GE(v, 0.0);
  const double var = 1e-6 * (1.0 - 2.0 / std::numbers::pi);
  const Moments m = moments(l);
  EXPECT_NEAR(m.mean, 0.001 * std::sqrt(2.0 / std::numbers::pi), 5.0 * std::sqrt(var / n));
  EXPECT_NEAR(m.variance, var, 0.05 * var);  // half-normal kurtosis: a wider, still 5σ, margin
}

TEST(TimingModel, UniformJitterSpansItsWidth) {
  TimingProfile p;
  p.latency_s = 0.005;
  p.jitter = JitterKind::kUniform;
  p.jitter_s = 0.002;
  const int n = 100000;
  const std::vector<double> l = latencies(p, n);
  for (double v : l) {
    ASSERT_GE(v, 0.005 - 1e-9);
    ASSERT_LE(v, 0.007 + 1e-9);
  }
  const double var = 0.002 * 0.002 / 12.0;
  const Moments m = moments(l);
  EXPECT_NEAR(m.mean, 0.006, 5.0 * std::sqrt(var / n));
  // Variance of the sample variance of a uniform: (µ4 − σ⁴)/n, µ4 = 9σ⁴/5.
  EXPECT_NEAR(m.variance, var, 5.0 * var * std::sqrt(0.8 / n));
}

TEST(TimingModel, ExponentialJitterHasItsMean) {
  TimingProfile p;
  p.latency_s = 0.001;
  p.jitter = JitterKind::kExponential;
  p.jitter_s = 0.003;
  const int n = 200000;
  const std::vector<double> l = latencies(p, n);
  for (double v : l)
    ASSERT_GE(v, 0.001 - 1e-9);
  const Moments m = moments(l);
  EXPECT_NEAR(m.mean, 0.004, 5.0 * 0.003 / std::sqrt(n));
  // Exponential: σ = mean; µ4 = 9 mean⁴, so the variance estimate's σ is √(8/n) σ².
  EXPECT_NEAR(m.variance, 9e-6, 5.0 * 9e-6 * std::sqrt(8.0 / n));
}

TEST(TimingModel, DropoutRate) {
  TimingProfile p;
  p.dropout = 0.2;
  const int n = 100000;
  const double kept = static_cast<double>(latencies(p, n).size());
  EXPECT_NEAR(1.0 - kept / n, 0.2, 5.0 * std::sqrt(0.2 * 0.8 / n));

  p.dropout = 0.0;
  EXPECT_EQ(latencies(p, 1000).size(), 1000u);
  p.dropout = 1.0;
  EXPECT_TRUE(latencies(p, 1000).empty());
}

// Samples every tick with a latency spread of many ticks: a serial device
// still delivers them in order, so some are held back behind earlier ones.
TEST(TimingModel, ReleasesAreInFifoOrder) {
  TimingProfile p;
  p.rate_hz = 100.0;
  p.latency_s = 0.001;
  p.jitter = JitterKind::kExponential;
  p.jitter_s = 0.050;
  TimingModel t(p, kTick);
  RandomStream r(4);
  std::int64_t last = 0;
  int held = 0;
  for (std::int64_t i = 0; i < 10000; ++i) {
    const std::int64_t at = i * kTick;
    const auto rel = t.draw_release(at, r);
    ASSERT_FALSE(rel.dropped);
    ASSERT_GE(rel.release_ns, at + 1'000'000);
    ASSERT_GE(rel.release_ns, last) << i;
    held += rel.release_ns == last ? 1 : 0;
    last = rel.release_ns;
  }
  EXPECT_GT(held, 100);
}

class HistogramTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lauv_timing_model_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& text) {
    const fs::path p = dir_ / "latency.hist";
    std::ofstream(p) << text;
    return p;
  }
  ConfigFileError error_of(const std::string& text) {
    try {
      load_latency_distribution(write(text));
    } catch (const ConfigFileError& e) {
      return e;
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return ConfigFileError("", 0, "", "");
  }
  fs::path dir_;
};

// A file as cyclictest -h writes it: a comment header, one count column per
// thread, summary lines starting with '#'.
TEST_F(HistogramTest, DrawsReproduceTheFilesDistribution) {
  const fs::path file = write(
      "# Histogram\n"
      "000100 000010 000030\n"
      "000150 000000 000000\n"
      "000200 000100 000100\n"
      "\n"
      "000400 000050 000010\n"
      "# Total: 000000160 000000140\n"
      "# Max Latencies: 00400 00400\n");
  TimingProfile p;
  p.jitter = JitterKind::kHistogram;
  p.histogram = load_latency_distribution(file);
  ASSERT_EQ(p.histogram.total(), 300u);
  const std::vector<double> bins = {100e-6, 150e-6, 200e-6, 400e-6};
  const std::vector<double> prob = {40.0 / 300, 0.0, 200.0 / 300, 60.0 / 300};
  const int n = 200000;
  std::vector<int> seen(bins.size(), 0);
  for (double l : latencies(p, n)) {
    bool found = false;
    for (std::size_t i = 0; i < bins.size(); ++i) {
      // release_ns is rounded to the nanosecond
      if (std::abs(l - bins[i]) < 1e-9) {
        ++seen[i];
        found = true;
      }
    }
    ASSERT_TRUE(found) << l;
  }
  for (std::size_t i = 0; i < bins.size(); ++i) {
    const double f = static_cast<double>(seen[i]) / n;
    EXPECT_NEAR(f, prob[i], 5.0 * std::sqrt(prob[i] * (1.0 - prob[i]) / n) + 1e-12) << bins[i];
  }
}

TEST_F(HistogramTest, BadFilesNameTheLine) {
  struct Case {
    const char* text;
    int line;
  };
  for (const Case& c : {Case{"10 5\n5 3\n", 2}, Case{"# x\n-3 4\n", 2}, Case{"10 4.5\n", 1},
                        Case{"10\n", 1}, Case{"10 x\n", 1}, Case{"abc 4\n", 1}}) {
    const ConfigFileError e = error_of(c.text);
    EXPECT_EQ(e.line(), c.line) << c.text << " -> " << e.what();
  }
  EXPECT_NE(std::string(error_of("# nothing\n10 0\n").what()).find("no counts"), std::string::npos);
  try {
    load_latency_distribution(dir_ / "missing.hist");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const ConfigFileError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.hist"), std::string::npos);
  }
}

}  // namespace
}  // namespace lauv::drivers
