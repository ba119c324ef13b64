// The pieces of rt_tests/ that have behaviour: STATS from samples and from
// histograms, the cyclictest and ddsperf output parsers, the allocation
// counter. Expected values are worked out by hand in the comments.
#include <gtest/gtest.h>

#include <memory>
#include <thread>

#include "lauv/rt_tests/alloc_counter.hpp"
#include "lauv/rt_tests/stats.hpp"

namespace lauv::rt_tests {
namespace {

TEST(StatsOfSamples, NearestRankPercentilesMinMeanMax) {
  // 1..1000 in reverse: mean 500.5; p50 = 500th smallest = 500; p99 = 990th;
  // p99.9 = 999th.
  std::vector<double> v;
  for (int i = 1000; i >= 1; --i)
    v.push_back(i);
  const Stats s = stats_of_samples(v);
  EXPECT_EQ(s.samples, 1000u);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 1000);
  EXPECT_DOUBLE_EQ(s.mean, 500.5);
  EXPECT_DOUBLE_EQ(s.p50, 500);
  EXPECT_DOUBLE_EQ(s.p99, 990);
  EXPECT_DOUBLE_EQ(s.p999, 999);
}

TEST(StatsOfSamples, SmallSetAndEmpty) {
  // {7, 3, 5}: ceil(0.5*3)=2nd -> 5; ceil(0.99*3)=3rd -> 7.
  const Stats s = stats_of_samples({7, 3, 5});
  EXPECT_DOUBLE_EQ(s.p50, 5);
  EXPECT_DOUBLE_EQ(s.p99, 7);
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_EQ(stats_of_samples({}).samples, 0u);
  EXPECT_EQ(stats_of_samples({}).to_json()["max"], 0.0);
}

TEST(StatsOfBins, UpperEdgeOfBinAndOverflowGivesMax) {
  // bins: 2 µs: 60, 5 µs: 39, 1 overflow (max 250): n = 100.
  // p50: rank 50 -> bin 2 -> 3 µs; p99: rank 99 -> bin 5 -> 6 µs;
  // p99.9: rank 100 lies in the overflow -> max 250.
  std::vector<std::uint64_t> bins(10, 0);
  bins[2] = 60;
  bins[5] = 39;
  const Stats s = stats_of_bins(bins, 1, 2.1, 6.0, 250);
  EXPECT_EQ(s.samples, 100u);
  EXPECT_DOUBLE_EQ(s.p50, 3);
  EXPECT_DOUBLE_EQ(s.p99, 6);
  EXPECT_DOUBLE_EQ(s.p999, 250);
  EXPECT_DOUBLE_EQ(s.min, 2.1);
}

TEST(StatsOfBins, PercentileNeverAboveTheMaximum) {
  // One sample of 5.3 µs in bin 5: the bin's upper edge 6 µs is above the
  // maximum, so every percentile is the maximum 5.3.
  std::vector<std::uint64_t> bins(10, 0);
  bins[5] = 1;
  const Stats s = stats_of_bins(bins, 0, 5.3, 5.3, 5.3);
  EXPECT_DOUBLE_EQ(s.p50, 5.3);
  EXPECT_DOUBLE_EQ(s.p999, 5.3);
}

TEST(Ratio, DividesAndNullsOnZero) {
  Stats a, b;
  a.p99 = 30;
  b.p99 = 20;
  a.max = 5;
  const nlohmann::json r = ratio_json(a, b);
  EXPECT_DOUBLE_EQ(r["p99"].get<double>(), 1.5);
  EXPECT_TRUE(r["max"].is_null());
  EXPECT_TRUE(r["p999"].is_null());
}

// Captured on this VM: cyclictest V 2.40, `cyclictest -m -p 80 -i 1000 -D 2 -q
// -h 50 --histfile=...`, verbatim (cyclictest itself shortens the overflow
// list).
const char* const kCyclictestSample =
    "# Histogram\n"
    "000000 000000\n"
    "000001 000000\n"
    "000002 000000\n"
    "000003 000000\n"
    "000004 000000\n"
    "000005 000000\n"
    "000006 000000\n"
    "000007 000000\n"
    "000008 000000\n"
    "000009 000000\n"
    "000010 000000\n"
    "000011 000000\n"
    "000012 000000\n"
    "000013 000000\n"
    "000014 000000\n"
    "000015 000001\n"
    "000016 000000\n"
    "000017 000000\n"
    "000018 000001\n"
    "000019 000001\n"
    "000020 000000\n"
    "000021 000000\n"
    "000022 000002\n"
    "000023 000000\n"
    "000024 000002\n"
    "000025 000012\n"
    "000026 000041\n"
    "000027 000058\n"
    "000028 000101\n"
    "000029 000119\n"
    "000030 000127\n"
    "000031 000099\n"
    "000032 000103\n"
    "000033 000092\n"
    "000034 000083\n"
    "000035 000077\n"
    "000036 000065\n"
    "000037 000083\n"
    "000038 000066\n"
    "000039 000076\n"
    "000040 000054\n"
    "000041 000060\n"
    "000042 000061\n"
    "000043 000077\n"
    "000044 000061\n"
    "000045 000057\n"
    "000046 000063\n"
    "000047 000037\n"
    "000048 000035\n"
    "000049 000034\n"
    "# Total: 000001748\n"
    "# Min Latencies: 00015\n"
    "# Avg Latencies: 00046\n"
    "# Max Latencies: 01602\n"
    "# Histogram Overflows: 00248\n"
    "# Histogram Overflow at cycle number:\n"
    "# Thread 0: 00011 00013 00032 00074 00080 00087 00103 00105 00107 00109 00116 00143 00156 "
    "00172 00180 00184 00198 00202 00204 00205 00206 00209 00211 00222 00234 00238 00239 00240 "
    "00242 00251 00256 00258 00260 00268 00271 00273 00281 00284 00285 00287 00290 00300 00304 "
    "00309 00313 00319 00332 00339 00340 00344 # 00198 others\n";

TEST(CyclictestParser, ReadsRealOutput) {
  std::string error;
  const auto h = parse_cyclictest_histogram(kCyclictestSample, &error);
  ASSERT_TRUE(h) << error;
  EXPECT_EQ(h->total, 1748u);
  EXPECT_EQ(h->overflows, 248u);
  EXPECT_DOUBLE_EQ(h->min, 15);
  EXPECT_DOUBLE_EQ(h->avg, 46);
  EXPECT_DOUBLE_EQ(h->max, 1602);
  ASSERT_EQ(h->bins.size(), 50u);
  EXPECT_EQ(h->bins[15], 1u);
  EXPECT_EQ(h->bins[30], 127u);
  EXPECT_EQ(h->bins[49], 34u);
  const Stats s = h->stats();
  // n = 1748 + 248 = 1996. Cumulative: bins 15..28 = 1+1+1+2+2+12+41+58+101
  // = 219; +119 (29) = 338; +127 = 465; +99 = 564; +103 = 667; +92 = 759;
  // +83 (34) = 842; +77 (35) = 919; +65 (36) = 984; +83 (37) = 1067 >= 998
  // (rank of p50 = ceil(998)) -> bin 37 -> 38 µs. p99 rank 1977 > 1748: in the
  // overflow -> max.
  EXPECT_EQ(s.samples, 1996u);
  EXPECT_DOUBLE_EQ(s.p50, 38);
  EXPECT_DOUBLE_EQ(s.p99, 1602);
  EXPECT_DOUBLE_EQ(s.mean, 46);
}

TEST(CyclictestParser, RejectsOtherText) {
  std::string error;
  EXPECT_FALSE(parse_cyclictest_histogram("T: 0 ( 1234) P:80 I:1000 C: 100\n", &error));
  EXPECT_NE(error.find("# Histogram"), std::string::npos);
  EXPECT_FALSE(parse_cyclictest_histogram("# Histogram\n000001 000002\n", &error));
  EXPECT_NE(error.find("summary"), std::string::npos);
  EXPECT_FALSE(parse_cyclictest_histogram("# Histogram\nabc def\n", &error));
}

// Captured on this VM: ddsperf -D 3 -i 152 ping 100Hz against a ddsperf pong.
const char* const kDdsperfSample =
    "[19851] participant vm:19851: new (self)\n"
    "[19851] participant vm:19830: new\n"
    "[19851] 1.001  vm:19830 size 12 mean 264.123us min 42.100us 50% 69.948us 90% 973.611us "
    "99% 2600.336us max 2600.336us cnt 96\n"
    "[19851] 1.001  rss:7.4MB vcsw:260 ivcsw:29 ddsperf:1%+1%\n"
    "[19851] 2.001  vm:19830 size 12 mean 545.533us min 66.571us 50% 162.260us 90% 1932.143us "
    "99% 2821.048us max 2821.048us cnt 99\n"
    "[19851] 3.000  vm:19830 size 12 mean 945.408us min 66.242us 50% 460.440us 90% 2710.642us "
    "99% 4853.905us max 4853.905us cnt 100\n";

TEST(DdsperfParser, CombinesTheSeconds) {
  std::string error;
  const auto s = parse_ddsperf_ping(kDdsperfSample, &error);
  ASSERT_TRUE(s) << error;
  // cnt 96 + 99 + 100 = 295; mean (264.123*96 + 545.533*99 + 945.408*100) / 295
  // = (25355.808 + 54007.767 + 94540.8) / 295 = 173904.375 / 295 = 589.5063559...
  EXPECT_EQ(s->samples, 295u);
  EXPECT_NEAR(s->mean, 589.50636, 1e-4);
  EXPECT_DOUBLE_EQ(s->min, 42.1);
  EXPECT_DOUBLE_EQ(s->max, 4853.905);
  EXPECT_DOUBLE_EQ(s->p99, 4853.905);
  // medians sorted: 69.948 (96), 162.260 (99), ...: rank ceil(147.5) = 148 > 96
  // -> 162.260.
  EXPECT_DOUBLE_EQ(s->p50, 162.26);
  EXPECT_FALSE(parse_ddsperf_ping("ddsperf: no peers\n", &error));
}

TEST(AllocCounter, CountsTheCountedThreadOnly) {
  alloc::reset();
  alloc::enable(true);
  std::thread other([] {
    auto p = std::make_unique<int>(1);  // not counted: this thread is not marked
    EXPECT_EQ(*p, 1);
  });
  other.join();
  EXPECT_EQ(alloc::count(), 0u);
  alloc::count_this_thread(true);
  auto q = std::make_unique<double>(2.0);
  alloc::count_this_thread(false);
  alloc::enable(false);
  EXPECT_EQ(*q, 2.0);
  EXPECT_EQ(alloc::count(), 1u);
  EXPECT_FALSE(alloc::first_backtrace().empty());
}

TEST(AllocCounter, CountsMallocWhenInterposed) {
  if (!alloc::counts_malloc())
    GTEST_SKIP() << "sanitizer build: malloc belongs to the sanitizer";
  alloc::reset();
  alloc::enable(true);
  alloc::count_this_thread(true);
  void* volatile p = std::malloc(64);
  alloc::count_this_thread(false);
  alloc::enable(false);
  std::free(p);
  EXPECT_EQ(alloc::count(), 1u);
}

TEST(AllocCounter, NothingCountsWhileDisabled) {
  alloc::reset();
  alloc::count_this_thread(true);
  auto q = std::make_unique<int>(3);
  alloc::count_this_thread(false);
  EXPECT_EQ(*q, 3);
  EXPECT_EQ(alloc::count(), 0u);
}

}  // namespace
}  // namespace lauv::rt_tests
