// A fixed-size latency histogram: samples recorded in nanoseconds, counted in
// 1 µs bins up to a configured range plus an overflow count, with min, mean,
// max, percentiles and merging. It prints the text format of `cyclictest -h`
// (rt-tests 2.4), so the plotting scripts written for cyclictest work on the
// daemon's own measurements, and JSON for reports.
//
// All memory is allocated by the constructor; record() never allocates, never
// locks and is O(1), so the loop thread can call it every tick.
//
// Percentile definition: percentile(p) is the upper edge (i + 1) µs of the
// first bin i at which the cumulative count reaches ceil(p * count) (at least
// one sample) -- the smallest bin edge such that at least a fraction p of the
// samples is below it -- or the recorded maximum where that is smaller (the
// maximum's own bin: an edge above every sample would report a latency that
// never happened). If the rank lies among the overflow samples the result is
// the recorded maximum, the only thing known about them. So p50 <= p99 <=
// p99.9 <= max always.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "lauv/platform/clock.hpp"

namespace lauv::platform {

class LatencyHistogram {
 public:
  /// Bin width: 1 µs.
  static constexpr Duration kBinWidth = std::chrono::microseconds(1);
  /// The largest range cyclictest accepts (its HIST_MAX), 1 s.
  static constexpr std::size_t kMaxBins = 1'000'000;

  /// `bins` bins: bin i counts latencies in [i, i + 1) µs; latencies of `bins`
  /// µs or more are overflows. Like cyclictest it remembers the sample numbers
  /// (0-based) of the first `bins` overflows. Throws std::invalid_argument if
  /// bins is 0 or above kMaxBins.
  explicit LatencyHistogram(std::size_t bins);

  /// Records one latency. A negative latency (a clock that went wrong) counts in
  /// bin 0 and shows as such in min().
  void record(Duration latency) noexcept;

  /// Adds `other` as if its samples had been recorded after this one's (its
  /// overflow sample numbers are shifted by count()). Throws
  /// std::invalid_argument if the bin counts differ.
  void merge(const LatencyHistogram& other);

  void reset() noexcept;

  std::size_t bins() const noexcept { return counts_.size(); }
  std::uint64_t count() const noexcept { return count_; }  ///< all samples, overflows included
  std::uint64_t bin_count(std::size_t i) const noexcept { return i < bins() ? counts_[i] : 0; }
  std::uint64_t in_range_count() const noexcept { return count_ - overflow_; }
  std::uint64_t overflow_count() const noexcept { return overflow_; }
  /// Sample numbers of the first overflows (at most bins() of them).
  std::span<const std::uint64_t> overflow_samples() const noexcept {
    return {overflow_at_.data(), overflow_stored_};
  }

  /// Exact extremes and mean of the recorded nanoseconds; 0 when empty.
  Duration min() const noexcept { return Duration{count_ ? min_ns_ : 0}; }
  Duration max() const noexcept { return Duration{count_ ? max_ns_ : 0}; }
  double mean_ns() const noexcept;
  /// See the definition at the top of this header. 0 when empty. Throws
  /// std::invalid_argument unless 0 <= p <= 1.
  Duration percentile(double p) const;

  /// One JSON object: unit, bins, count, overflow, min/mean/max, p50/p99/p99.9
  /// (ns; null when empty), the non-zero bins keyed by their lower edge in µs,
  /// and the overflow sample numbers.
  std::string to_json() const;

  /// The sum of each sample's whole microseconds, which is what cyclictest
  /// averages for its "# Avg Latencies" line.
  std::int64_t sum_truncated_us() const noexcept { return sum_us_; }

 private:
  std::vector<std::uint64_t> counts_;
  std::vector<std::uint64_t> overflow_at_;  // capacity bins(), filled up to overflow_stored_
  std::size_t overflow_stored_ = 0;
  std::uint64_t count_ = 0;
  std::uint64_t overflow_ = 0;
  std::int64_t min_ns_ = 0;
  std::int64_t max_ns_ = 0;
  std::int64_t sum_ns_ = 0;  // saturating
  std::int64_t sum_us_ = 0;  // saturating
};

/// Writes histograms as the columns (threads) of `cyclictest -h` output:
/// "# Histogram", one "%06d %06lu[\t%06lu...]" line per bin, then "# Total:",
/// "# Min Latencies:", "# Avg Latencies:", "# Max Latencies:",
/// "# Histogram Overflows:", "# Histogram Overflow at cycle number:" and one
/// "# Thread N:" line per column, then an empty line. Values are whole µs
/// (negative shown as 0). Throws std::invalid_argument if `columns` is empty,
/// holds a null pointer, or the columns differ in bins.
void write_cyclictest_histogram(std::ostream& out,
                                std::span<const LatencyHistogram* const> columns);
void write_cyclictest_histogram(std::ostream& out, const LatencyHistogram& histogram);

}  // namespace lauv::platform
