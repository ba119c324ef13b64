// When a simulated device samples and when its sample leaves the device.
//
// Schedule: a device samples every `period_ticks` ticks, starting at tick
// `phase_ticks` (so that devices of the same rate can be spread over the
// ticks). The rate must give a whole number of ticks: a rate that does not
// (3 Hz at 100 Hz) is refused with a ConfigFileError at the rate's key,
// rather than silently rounded, because a rounded rate is a different device.
//
// Release: sample time + latency, latency = constant part + jitter drawn
// from the device's own stream (none, normal truncated at zero, uniform,
// exponential, or a histogram measured on the real device). A serial device
// delivers in order, so a release is never earlier than the previous one of
// the same device (FIFO). A sample may be lost (dropout probability).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lauv/model/random_stream.hpp"

namespace lauv::drivers {

/// Where a value came from, for errors found after parsing.
struct ConfigLocation {
  std::string file;
  int line = 0;
  std::string key;
};

/// A latency distribution measured on the real device. The file is text, one
/// bin per line: `latency_us count [count ...]`, whitespace separated; further
/// count columns are added (cyclictest -h prints one per thread, and this
/// format reads its output as is); blank lines and lines starting with '#'
/// are ignored (cyclictest's summary lines start with '#'). Latencies are
/// ≥ 0 and strictly increasing, counts are whole numbers ≥ 0, at least one
/// count is > 0. A draw returns one of the bin latencies with probability
/// count / total.
struct LatencyHistogram {
  std::vector<double> latency_s;          // bin latencies, ascending
  std::vector<std::uint64_t> cumulative;  // counts of bins 0..i
  std::uint64_t total() const noexcept { return cumulative.empty() ? 0 : cumulative.back(); }
};

/// Reads a histogram file; a ConfigFileError naming the file and the line.
LatencyHistogram load_latency_histogram(const std::filesystem::path& path);

enum class JitterKind { kNone, kNormal, kUniform, kExponential, kHistogram };

struct TimingProfile {
  double rate_hz = 1.0;
  std::int64_t phase_ticks = 0;  // first sample at this tick, then every period
  double latency_s = 0.0;        // constant part of the latency, ≥ 0
  JitterKind jitter = JitterKind::kNone;
  /// normal: σ (the total latency is resampled until ≥ 0); uniform: width,
  /// jitter in [0, width); exponential: mean. Unused for none and histogram.
  double jitter_s = 0.0;
  LatencyHistogram histogram;    // jitter: histogram (added to latency_s)
  double dropout = 0.0;          // probability that a sample is lost, [0, 1]
  ConfigLocation rate_location;  // the rate's key, for the whole-ticks check
};

/// Ticks between samples at `rate_hz`, or a ConfigFileError at `where` if
/// the rate is not positive, faster than the tick or not a whole number of ticks.
std::int64_t ticks_per_sample(double rate_hz, std::int64_t tick_period_ns,
                              const ConfigLocation& where);

class TimingModel {
 public:
  struct Release {
    bool dropped = false;
    std::int64_t release_ns = 0;
  };

  /// Throws ConfigFileError if the rate is not a whole number of ticks.
  TimingModel(const TimingProfile& profile, std::int64_t tick_period_ns);

  std::int64_t period_ticks() const noexcept { return period_ticks_; }
  std::int64_t period_ns() const noexcept { return period_ticks_ * tick_period_ns_; }
  double rate_hz() const noexcept;
  bool due(std::int64_t tick) const noexcept;

  /// Whether the sample taken at `sample_time_ns` is lost and, if not, when
  /// it leaves the device. Draws one uniform (dropout) and the latency,
  /// whether or not the sample is dropped.
  Release draw_release(std::int64_t sample_time_ns, model::RandomStream& random) noexcept;
  /// One latency draw, s (≥ 0): constant part plus jitter.
  double draw_latency_s(model::RandomStream& random) noexcept;

  const TimingProfile& profile() const noexcept { return profile_; }

 private:
  TimingProfile profile_;
  std::int64_t tick_period_ns_;
  std::int64_t period_ticks_;
  std::int64_t last_release_ns_;
};

}  // namespace lauv::drivers
