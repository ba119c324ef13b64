#include "lauv/platform/latency_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

namespace lauv::platform {
namespace {

std::int64_t saturating_add(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) {
    return b > 0 ? std::numeric_limits<std::int64_t>::max()
                 : std::numeric_limits<std::int64_t>::min();
  }
  return r;
}

// Whole microseconds for the text format, which is unsigned.
unsigned long whole_us(std::int64_t ns) noexcept {
  return ns <= 0 ? 0UL : static_cast<unsigned long>(ns / 1000);
}

}  // namespace

LatencyHistogram::LatencyHistogram(std::size_t bins) {
  if (bins == 0 || bins > kMaxBins) {
    throw std::invalid_argument("LatencyHistogram: bins must be 1.." + std::to_string(kMaxBins) +
                                " (1 us each), got " + std::to_string(bins));
  }
  counts_.assign(bins, 0);
  overflow_at_.assign(bins, 0);
}

void LatencyHistogram::record(Duration latency) noexcept {
  const std::int64_t ns = latency.count();
  const std::uint64_t sample_number = count_;
  if (count_ == 0 || ns < min_ns_)
    min_ns_ = ns;
  if (count_ == 0 || ns > max_ns_)
    max_ns_ = ns;
  ++count_;
  sum_ns_ = saturating_add(sum_ns_, ns);
  sum_us_ = saturating_add(sum_us_, ns / 1000);
  const std::uint64_t bin = ns <= 0 ? 0 : static_cast<std::uint64_t>(ns) / 1000;
  if (bin >= counts_.size()) {
    ++overflow_;
    if (overflow_stored_ < overflow_at_.size())
      overflow_at_[overflow_stored_++] = sample_number;
  } else {
    ++counts_[bin];
  }
}

void LatencyHistogram::merge(const LatencyHistogram& other) {
  if (other.bins() != bins()) {
    throw std::invalid_argument("LatencyHistogram::merge: bins differ (" + std::to_string(bins()) +
                                " vs " + std::to_string(other.bins()) + ")");
  }
  if (other.count_ == 0)
    return;
  for (std::size_t i = 0; i < counts_.size(); ++i)
    counts_[i] += other.counts_[i];
  for (std::size_t i = 0; i < other.overflow_stored_ && overflow_stored_ < overflow_at_.size();
       ++i) {
    overflow_at_[overflow_stored_++] = count_ + other.overflow_at_[i];
  }
  if (count_ == 0 || other.min_ns_ < min_ns_)
    min_ns_ = other.min_ns_;
  if (count_ == 0 || other.max_ns_ > max_ns_)
    max_ns_ = other.max_ns_;
  count_ += other.count_;
  overflow_ += other.overflow_;
  sum_ns_ = saturating_add(sum_ns_, other.sum_ns_);
  sum_us_ = saturating_add(sum_us_, other.sum_us_);
}

void LatencyHistogram::reset() noexcept {
  std::fill(counts_.begin(), counts_.end(), 0);
  overflow_stored_ = 0;
  count_ = overflow_ = 0;
  min_ns_ = max_ns_ = sum_ns_ = sum_us_ = 0;
}

double LatencyHistogram::mean_ns() const noexcept {
  return count_ ? static_cast<double>(sum_ns_) / static_cast<double>(count_) : 0.0;
}

Duration LatencyHistogram::percentile(double p) const {
  if (!(p >= 0.0 && p <= 1.0)) {  // also rejects NaN
    throw std::invalid_argument("LatencyHistogram::percentile: p must be in [0, 1], got " +
                                std::to_string(p));
  }
  if (count_ == 0)
    return Duration{0};
  // ceil(p * n), made immune to p's binary representation: 0.9 is stored as
  // 0.900000000000000022, and 0.9 * 10 must still need 9 samples, not 10.
  const long double x = static_cast<long double>(p) * static_cast<long double>(count_);
  auto needed = static_cast<std::uint64_t>(std::ceil(x - x * 1e-12L));
  needed = std::clamp<std::uint64_t>(needed, 1, count_);
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    cumulative += counts_[i];
    if (cumulative >= needed)  // the bin's upper edge, but never above the largest sample
      return std::min(kBinWidth * static_cast<std::int64_t>(i + 1), max());
  }
  return max();  // the rank is among the overflows
}

std::string LatencyHistogram::to_json() const {
  nlohmann::ordered_json j;
  j["unit"] = "ns";
  j["bin_width_ns"] = kBinWidth.count();
  j["bins"] = bins();
  j["count"] = count_;
  j["overflow"] = overflow_;
  if (count_ == 0) {
    for (const char* k : {"min_ns", "mean_ns", "max_ns", "p50_ns", "p99_ns", "p999_ns"}) {
      j[k] = nullptr;
    }
  } else {
    j["min_ns"] = min().count();
    j["mean_ns"] = mean_ns();
    j["max_ns"] = max().count();
    j["p50_ns"] = percentile(0.5).count();
    j["p99_ns"] = percentile(0.99).count();
    j["p999_ns"] = percentile(0.999).count();
  }
  nlohmann::ordered_json hist = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    if (counts_[i] != 0)
      hist[std::to_string(i)] = counts_[i];
  }
  j["histogram_us"] = std::move(hist);
  j["overflow_samples"] =
      std::vector<std::uint64_t>(overflow_at_.begin(), overflow_at_.begin() + overflow_stored_);
  return j.dump(2);
}

void write_cyclictest_histogram(std::ostream& out,
                                std::span<const LatencyHistogram* const> columns) {
  if (columns.empty()) {
    throw std::invalid_argument("write_cyclictest_histogram: no histograms");
  }
  for (const LatencyHistogram* h : columns) {
    if (h == nullptr || h->bins() != columns.front()->bins()) {
      throw std::invalid_argument(
          "write_cyclictest_histogram: every column needs a histogram with the same bins");
    }
  }
  char buf[64];
  auto put = [&](const char* fmt, auto value) {
    std::snprintf(buf, sizeof buf, fmt, value);
    out << buf;
  };
  // The same printf formats as cyclictest's print_hist, so the output is
  // byte-for-byte what plotting scripts for `cyclictest -h` parse.
  out << "# Histogram\n";
  for (std::size_t i = 0; i < columns.front()->bins(); ++i) {
    put("%06d ", static_cast<int>(i));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c != 0)
        out << '\t';
      put("%06lu", static_cast<unsigned long>(columns[c]->bin_count(i)));
    }
    out << '\n';
  }
  out << "# Total:";
  for (const auto* h : columns)
    put(" %09llu", static_cast<unsigned long long>(h->in_range_count()));
  out << "\n# Min Latencies:";
  for (const auto* h : columns)
    put(" %05lu", whole_us(h->min().count()));
  out << "\n# Avg Latencies:";
  for (const auto* h : columns) {
    const auto n = static_cast<std::int64_t>(h->count());
    const std::int64_t avg_us = n ? h->sum_truncated_us() / n : 0;  // truncated, as cyclictest
    put(" %05lu", avg_us > 0 ? static_cast<unsigned long>(avg_us) : 0UL);
  }
  out << "\n# Max Latencies:";
  for (const auto* h : columns)
    put(" %05lu", whole_us(h->max().count()));
  out << "\n# Histogram Overflows:";
  for (const auto* h : columns)
    put(" %05lu", static_cast<unsigned long>(h->overflow_count()));
  out << "\n# Histogram Overflow at cycle number:\n";
  for (std::size_t c = 0; c < columns.size(); ++c) {
    put("# Thread %d:", static_cast<int>(c));
    const auto stored = columns[c]->overflow_samples();
    for (const std::uint64_t s : stored)
      put(" %05lu", static_cast<unsigned long>(s));
    if (stored.size() < columns[c]->overflow_count()) {
      put(" # %05lu others",
          static_cast<unsigned long>(columns[c]->overflow_count() - stored.size()));
    }
    out << '\n';
  }
  out << '\n';
}

void write_cyclictest_histogram(std::ostream& out, const LatencyHistogram& histogram) {
  const LatencyHistogram* one[] = {&histogram};
  write_cyclictest_histogram(out, std::span<const LatencyHistogram* const>(one));
}

}  // namespace lauv::platform
