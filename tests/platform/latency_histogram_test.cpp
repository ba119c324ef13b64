#include "lauv/platform/latency_histogram.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lauv::platform {
namespace {

// The hand-computed sample set, in ns, in recording order. With 10 bins of 1 us:
//   bin 0: 500                 -> 1   cumulative 1
//   bin 1: 1500 1700           -> 2   cumulative 3
//   bin 2: 2200 2999           -> 2   cumulative 5
//   bin 3: 3000 3001           -> 2   cumulative 7
//   bin 4: 4500                -> 1   cumulative 8
//   bin 9: 9999                -> 1   cumulative 9
//   overflow: 12000 (sample 9) -> 1   total 10
// sum = 41399 ns, mean 4139.9 ns; whole-us sum 0+1+1+2+2+3+3+4+9+12 = 37.
const std::vector<std::int64_t> kSamples = {500,  1500, 1700, 2200, 2999,
                                            3000, 3001, 4500, 9999, 12000};

LatencyHistogram make(const std::vector<std::int64_t>& ns, std::size_t bins = 10) {
  LatencyHistogram h(bins);
  for (std::int64_t v : ns)
    h.record(Duration{v});
  return h;
}

TEST(LatencyHistogram, BinsCountsMinMeanMax) {
  const auto h = make(kSamples);
  EXPECT_EQ(h.count(), 10U);
  EXPECT_EQ(h.in_range_count(), 9U);
  EXPECT_EQ(h.overflow_count(), 1U);
  const std::uint64_t expected_bins[10] = {1, 2, 2, 2, 1, 0, 0, 0, 0, 1};
  for (std::size_t i = 0; i < 10; ++i)
    EXPECT_EQ(h.bin_count(i), expected_bins[i]) << "bin " << i;
  EXPECT_EQ(h.min(), Duration{500});
  EXPECT_EQ(h.max(), Duration{12000});
  EXPECT_DOUBLE_EQ(h.mean_ns(), 4139.9);
  EXPECT_EQ(h.sum_truncated_us(), 37);
  ASSERT_EQ(h.overflow_samples().size(), 1U);
  EXPECT_EQ(h.overflow_samples()[0], 9U);
}

TEST(LatencyHistogram, PercentilesAgainstHandComputedRanks) {
  const auto h = make(kSamples);
  // needed = ceil(p * 10); result = upper edge of the bin where the cumulative count reaches it.
  EXPECT_EQ(h.percentile(0.0), Duration{1000});    // needed 1 (at least one) -> bin 0
  EXPECT_EQ(h.percentile(0.10), Duration{1000});   // 1 -> bin 0
  EXPECT_EQ(h.percentile(0.25), Duration{2000});   // 3 -> bin 1
  EXPECT_EQ(h.percentile(0.50), Duration{3000});   // 5 -> bin 2
  EXPECT_EQ(h.percentile(0.70), Duration{4000});   // 7 -> bin 3
  EXPECT_EQ(h.percentile(0.75), Duration{5000});   // 8 -> bin 4
  EXPECT_EQ(h.percentile(0.90), Duration{10000});  // 9 -> bin 9 (0.9 is stored above 0.9)
  EXPECT_EQ(h.percentile(0.99), Duration{12000});  // 10 -> overflow: the maximum
  EXPECT_EQ(h.percentile(0.999), Duration{12000});
  EXPECT_EQ(h.percentile(1.0), Duration{12000});
}

TEST(LatencyHistogram, PercentilesOfAThousandSamples) {
  // 990 samples at 5.5 us, 9 at 20.1 us, 1 at 70 us; 100 bins.
  LatencyHistogram h(100);
  for (int i = 0; i < 990; ++i)
    h.record(Duration{5500});
  for (int i = 0; i < 9; ++i)
    h.record(Duration{20100});
  h.record(Duration{70000});
  EXPECT_EQ(h.percentile(0.5), Duration{6000});     // needed 500 -> bin 5
  EXPECT_EQ(h.percentile(0.99), Duration{6000});    // needed 990 -> bin 5
  EXPECT_EQ(h.percentile(0.991), Duration{21000});  // needed 991 -> bin 20
  EXPECT_EQ(h.percentile(0.999), Duration{21000});  // needed 999 -> bin 20
  EXPECT_EQ(h.percentile(1.0), Duration{70000});    // needed 1000 -> bin 70: its edge, 71 us,
                                                    // is above the maximum, which it gives
}

// No percentile above the recorded maximum (issue 16: "p99.9 421 max 420"):
// the top samples in the maximum's bin give the maximum, not the bin's edge.
TEST(LatencyHistogram, NoPercentileIsAboveTheMaximum) {
  LatencyHistogram h(1000);
  for (int i = 0; i < 999; ++i)
    h.record(Duration{5'000});
  h.record(Duration{420'300});
  h.record(Duration{420'900});  // the maximum, in bin 420 with the one before
  for (double p : {0.5, 0.9, 0.99, 0.999, 1.0})
    EXPECT_LE(h.percentile(p), h.max()) << p;
  EXPECT_EQ(h.percentile(0.99), Duration{6'000});     // needed 991: bin 5's edge
  EXPECT_EQ(h.percentile(0.999), Duration{420'900});  // needed 1000: bin 420, edge 421 us > max
  EXPECT_EQ(h.percentile(1.0), Duration{420'900});
}

TEST(LatencyHistogram, RangeEdgesOverflowAndNegative) {
  LatencyHistogram h(10);
  h.record(Duration{9999});   // last bin
  h.record(Duration{10000});  // exactly the range: overflow
  h.record(Duration{-250});   // a clock gone wrong: bin 0, min shows it
  EXPECT_EQ(h.bin_count(9), 1U);
  EXPECT_EQ(h.bin_count(0), 1U);
  EXPECT_EQ(h.overflow_count(), 1U);
  EXPECT_EQ(h.min(), Duration{-250});
  EXPECT_EQ(h.bin_count(10), 0U);  // out of range index reads 0
  // Extremes do not overflow the sums (saturating) or crash.
  h.record(Duration{std::numeric_limits<std::int64_t>::max()});
  h.record(Duration{std::numeric_limits<std::int64_t>::max()});
  EXPECT_EQ(h.overflow_count(), 3U);
  EXPECT_TRUE(std::isfinite(h.mean_ns()));
}

TEST(LatencyHistogram, OverflowSampleNumbersAreCappedAtTheBinCount) {
  LatencyHistogram h(3);
  h.record(Duration{500});  // sample 0, in range
  for (int i = 0; i < 5; ++i)
    h.record(Duration{5000});  // samples 1..5, overflows
  EXPECT_EQ(h.overflow_count(), 5U);
  ASSERT_EQ(h.overflow_samples().size(), 3U);
  EXPECT_EQ(h.overflow_samples()[0], 1U);
  EXPECT_EQ(h.overflow_samples()[2], 3U);
}

TEST(LatencyHistogram, MergeEqualsRecordingEverythingInOne) {
  const std::vector<std::int64_t> first(kSamples.begin(), kSamples.begin() + 5);
  const std::vector<std::int64_t> second(kSamples.begin() + 5, kSamples.end());
  auto merged = make(first);
  merged.merge(make(second));
  const auto all = make(kSamples);
  EXPECT_EQ(merged.count(), all.count());
  for (std::size_t i = 0; i < 10; ++i)
    EXPECT_EQ(merged.bin_count(i), all.bin_count(i));
  EXPECT_EQ(merged.overflow_count(), 1U);
  EXPECT_EQ(merged.min(), Duration{500});
  EXPECT_EQ(merged.max(), Duration{12000});
  EXPECT_DOUBLE_EQ(merged.mean_ns(), 4139.9);
  ASSERT_EQ(merged.overflow_samples().size(), 1U);
  EXPECT_EQ(merged.overflow_samples()[0], 9U);  // sample 4 of the second, after 5 of the first
  EXPECT_EQ(merged.percentile(0.5), Duration{3000});

  LatencyHistogram empty(10);
  empty.merge(make({7000}));
  EXPECT_EQ(empty.min(), Duration{7000});
  EXPECT_EQ(empty.max(), Duration{7000});

  LatencyHistogram other_range(20);
  EXPECT_THROW(merged.merge(other_range), std::invalid_argument);
}

TEST(LatencyHistogram, EmptyAndResetAndBadArguments) {
  LatencyHistogram h(10);
  EXPECT_EQ(h.count(), 0U);
  EXPECT_EQ(h.min(), Duration{0});
  EXPECT_EQ(h.max(), Duration{0});
  EXPECT_EQ(h.mean_ns(), 0.0);
  EXPECT_EQ(h.percentile(0.5), Duration{0});
  h.record(Duration{3000});
  h.reset();
  EXPECT_EQ(h.count(), 0U);
  EXPECT_EQ(h.bin_count(3), 0U);
  EXPECT_THROW(h.percentile(1.5), std::invalid_argument);
  EXPECT_THROW(h.percentile(-0.1), std::invalid_argument);
  EXPECT_THROW(h.percentile(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(LatencyHistogram(0), std::invalid_argument);
  EXPECT_THROW(LatencyHistogram(LatencyHistogram::kMaxBins + 1), std::invalid_argument);
}

TEST(LatencyHistogram, JsonCarriesTheStatistics) {
  const auto j = nlohmann::json::parse(make(kSamples).to_json());
  EXPECT_EQ(j["unit"], "ns");
  EXPECT_EQ(j["bin_width_ns"], 1000);
  EXPECT_EQ(j["bins"], 10);
  EXPECT_EQ(j["count"], 10);
  EXPECT_EQ(j["overflow"], 1);
  EXPECT_EQ(j["min_ns"], 500);
  EXPECT_DOUBLE_EQ(j["mean_ns"].get<double>(), 4139.9);
  EXPECT_EQ(j["max_ns"], 12000);
  EXPECT_EQ(j["p50_ns"], 3000);
  EXPECT_EQ(j["p99_ns"], 12000);
  EXPECT_EQ(j["p999_ns"], 12000);
  const nlohmann::json bins = {{"0", 1}, {"1", 2}, {"2", 2}, {"3", 2}, {"4", 1}, {"9", 1}};
  EXPECT_EQ(j["histogram_us"], bins);
  EXPECT_EQ(j["overflow_samples"], nlohmann::json::array({9}));

  const auto empty = nlohmann::json::parse(LatencyHistogram(5).to_json());
  EXPECT_TRUE(empty["min_ns"].is_null());
  EXPECT_TRUE(empty["p99_ns"].is_null());
  EXPECT_EQ(empty["histogram_us"], nlohmann::json::object());
}

TEST(CyclictestFormat, SingleColumnByHand) {
  std::ostringstream out;
  write_cyclictest_histogram(out, make(kSamples));
  const std::string expected =
      "# Histogram\n"
      "000000 000001\n"
      "000001 000002\n"
      "000002 000002\n"
      "000003 000002\n"
      "000004 000001\n"
      "000005 000000\n"
      "000006 000000\n"
      "000007 000000\n"
      "000008 000000\n"
      "000009 000001\n"
      "# Total: 000000009\n"
      "# Min Latencies: 00000\n"
      "# Avg Latencies: 00003\n"
      "# Max Latencies: 00012\n"
      "# Histogram Overflows: 00001\n"
      "# Histogram Overflow at cycle number:\n"
      "# Thread 0: 00009\n"
      "\n";
  EXPECT_EQ(out.str(), expected);
}

TEST(CyclictestFormat, ColumnsAreTabSeparatedAndOverflowListsTruncated) {
  const auto a = make({1200, 1300, 2500}, 3);
  const auto b = make({2100, 5000, 6000, 7000, 8000, 9000}, 3);  // 5 overflows, 3 listed
  const LatencyHistogram* cols[] = {&a, &b};
  std::ostringstream out;
  write_cyclictest_histogram(out, cols);
  const std::string expected =
      "# Histogram\n"
      "000000 000000\t000000\n"
      "000001 000002\t000000\n"
      "000002 000001\t000001\n"
      "# Total: 000000003 000000001\n"
      "# Min Latencies: 00001 00002\n"
      "# Avg Latencies: 00001 00006\n"  // (1+1+2)/3 = 1, (2+5+6+7+8+9)/6 = 6
      "# Max Latencies: 00002 00009\n"
      "# Histogram Overflows: 00000 00005\n"
      "# Histogram Overflow at cycle number:\n"
      "# Thread 0:\n"
      "# Thread 1: 00001 00002 00003 # 00002 others\n"
      "\n";
  EXPECT_EQ(out.str(), expected);

  const LatencyHistogram c(4);
  const LatencyHistogram* mismatched[] = {&a, &c};
  EXPECT_THROW(write_cyclictest_histogram(out, mismatched), std::invalid_argument);
  EXPECT_THROW(write_cyclictest_histogram(out, std::span<const LatencyHistogram* const>{}),
               std::invalid_argument);
}

// Each line reduced to its shape: runs of digits become N.
std::vector<std::string> shapes(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  const std::regex digits("[0-9]+");
  bool in_histogram = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "# Histogram")
      in_histogram = true;
    if (!in_histogram)
      continue;  // cyclictest's own preamble
    if (line.rfind("# Thread", 0) == 0)
      line = line.substr(0, line.find(':') + 1);
    out.push_back(std::regex_replace(line, digits, "N"));
  }
  return out;
}

// The real cyclictest, if installed, and ours: the same lines in the same shape.
TEST(CyclictestFormat, SameShapeAsTheInstalledCyclictest) {
  FILE* p = popen("cyclictest -q -h 5 -t 2 -l 20 -i 200 2>/dev/null", "r");
  if (p == nullptr)
    GTEST_SKIP() << "cannot run cyclictest";
  std::string real;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr)
    real += buf;
  if (pclose(p) != 0 || real.find("# Histogram") == std::string::npos) {
    GTEST_SKIP() << "cyclictest (rt-tests) not installed or failed";
  }
  const auto a = make({1200, 3300, 80000}, 5);
  const auto b = make({2100, 4100}, 5);
  const LatencyHistogram* cols[] = {&a, &b};
  std::ostringstream ours;
  write_cyclictest_histogram(ours, cols);
  EXPECT_EQ(shapes(ours.str()), shapes(real)) << "cyclictest printed:\n" << real;
}

}  // namespace
}  // namespace lauv::platform
