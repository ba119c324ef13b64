// The timing of one recorded stream, fitted back into the device file's
// `timing:` keys (docs/drivers.md, "Timing model"):
// - period: the most common difference of consecutive measurement stamps,
//   exact in ns when the stamps are (the simulator's are tick × period); when
//   fewer than half the differences are that one value (stamps of real
//   drivers, taken on arrival), the median difference rounded to whole loop
//   ticks, flagged as estimated;
// - phase: the first stamp modulo the period, in loop ticks;
// - dropout: 1 − (received + lost in transport) / expected, expected from the
//   span of the stamps over the period, lost in transport from the gaps in
//   header.seq (the writer counts only what it wrote, so a sample the device
//   model dropped is no seq gap, one DDS lost is);
// - latency: hand-over (hand_over.hpp) − measurement stamp per sample; its
//   minimum rounded down to the µs is latency_s, the rest a histogram of µs
//   bins (the cyclictest format the device loader reads).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace lauv::fit {

/// One received sample: its header's stamp and seq, its hand-over if placed.
struct TimedSample {
  std::int64_t stamp_ns = 0;
  std::uint64_t seq = 0;
  std::optional<std::int64_t> hand_over_ns;
};

struct LatencySummary {
  std::uint64_t count = 0;  // samples with a hand-over
  std::int64_t min_ns = 0, p50_ns = 0, p99_ns = 0, max_ns = 0;
  std::int64_t base_us = 0;                    // latency_s in µs: the minimum rounded down
  std::map<std::int64_t, std::uint64_t> bins;  // (latency − base) in whole µs → count
  std::uint64_t negative = 0;                  // hand-over before the stamp: left out
};

struct TimingFit {
  std::uint64_t received = 0;
  std::uint64_t stamps = 0;  // distinct stamps: device samples (LBL: a report of several messages)
  std::int64_t period_ns = 0;
  bool period_estimated = false;            // not exactly periodic stamps: median, rounded to ticks
  double period_share = 0.0;                // share of the differences equal to period_ns
  std::int64_t phase_ns = 0;                // first stamp modulo the period
  std::optional<std::int64_t> phase_ticks;  // when phase_ns is whole loop ticks
  std::uint64_t expected = 0;
  std::uint64_t transport_lost = 0;  // seq gaps
  std::uint64_t duplicates = 0;      // repeated seq
  double dropout = 0.0;              // device dropout, clamped to [0, 1]
  LatencySummary latency;
};

/// Stamps (and hand-overs) beyond ±this are refused: their arithmetic
/// could overflow.
inline constexpr std::int64_t kMaxStampNs = std::int64_t{1} << 62;

/// Fits `samples` (any order). Throws std::invalid_argument with fewer than
/// two samples, samples that all have one stamp, a stamp beyond
/// ±kMaxStampNs or a loop period ≤ 0.
TimingFit fit_timing(std::vector<TimedSample> samples, std::int64_t loop_period_ns);

/// The latency histogram file: '#' comment lines, then `latency_us count`
/// per bin, ascending (drivers' load_latency_distribution reads it).
void write_latency_histogram(std::ostream& out, const LatencySummary& latency,
                             const std::string& comment);

/// The `timing:` keys, indented by `indent` spaces, `histogram_path` as given.
/// `sim_stamps`: the stamps are sim time (ticks from 0), so the phase means
/// something; stamps of real drivers (CLOCK_REALTIME) get phase_ticks 0.
std::string timing_yaml(const TimingFit& fit, int indent, const std::string& histogram_path,
                        bool sim_stamps);

}  // namespace lauv::fit
