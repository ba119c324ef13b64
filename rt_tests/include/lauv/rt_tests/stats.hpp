// Figures of the real-time measurement programs (rt_tests/, issue 6): the
// STATS object every report uses (samples, min, mean, p50, p99, p99.9, max in
// µs), computed from raw samples or from a 1 µs histogram, and the parsers of
// the baselines' output (cyclictest -h histograms, ddsperf ping lines).
//
// Percentiles of raw samples are nearest-rank: the ceil(p * n)-th smallest
// sample. Percentiles of a histogram follow platform::LatencyHistogram: the
// upper edge (i + 1) µs of the first bin i whose cumulative count reaches
// ceil(p * n), at most the recorded maximum; a rank among the overflows gives
// the maximum.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lauv::rt_tests {

struct Stats {  // µs
  std::uint64_t samples = 0;
  double min = 0, mean = 0, p50 = 0, p99 = 0, p999 = 0, max = 0;
  nlohmann::json to_json() const;
};

/// From raw samples in µs (any order). Empty: all zero.
Stats stats_of_samples(std::vector<double> us);

/// From counts of 1 µs bins (bin i: [i, i + 1) µs), `overflow` samples beyond
/// the last bin, and the exact min, mean and max (as cyclictest reports them).
Stats stats_of_bins(const std::vector<std::uint64_t>& bins, std::uint64_t overflow, double min,
                    double mean, double max);

/// {"p99": a.p99 / b.p99, "p999": ..., "max": ...}; null where b's value is 0.
nlohmann::json ratio_json(const Stats& a, const Stats& b);

/// One column of a `cyclictest -h N` histogram (--histfile or stdout).
struct CyclictestHistogram {
  std::vector<std::uint64_t> bins;  // index = µs
  std::uint64_t total = 0;          // "# Total:" (in-range samples, as cyclictest counts them)
  std::uint64_t overflows = 0;      // "# Histogram Overflows:"
  double min = 0, avg = 0, max = 0;
  Stats stats() const;  // samples = total + overflows
};

/// Parses the first thread's column; nullopt (and `error` set) if the text has
/// no histogram or lacks the summary lines.
std::optional<CyclictestHistogram> parse_cyclictest_histogram(const std::string& text,
                                                              std::string* error = nullptr);

/// ddsperf ping output: one line per second per peer,
/// "... size 12 mean 264.1us min 42.1us 50% 69.9us 90% ... 99% 2600.3us max 2600.3us cnt 96".
/// Combined: samples = sum of cnt, mean weighted by cnt, min and max exact,
/// p50 the cnt-weighted median of the per-second medians, p99 and p999 the
/// largest per-second 99 % (ddsperf prints no finer figure). Round-trip µs.
std::optional<Stats> parse_ddsperf_ping(const std::string& text, std::string* error = nullptr);

}  // namespace lauv::rt_tests
