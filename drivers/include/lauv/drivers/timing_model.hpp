// When a simulated device samples and when its sample leaves the device.
//
// Schedule: a device samples every `period_ticks` ticks, starting at tick
// `phase_ticks` (so that devices of the same rate can be spread over the
// ticks). The rate must give a whole number of ticks (platform/tick_rate.hpp):
// a rate that does not (3 Hz at 100 Hz) is refused by the device file's
// validation at the rate's key, rather than silently rounded.
//
// Release: sample time + latency, latency = constant part + jitter drawn
// from the device's own stream (none, normal truncated at zero, uniform,
// exponential, or a histogram measured on the real device). A serial device
// delivers in order, so a release is never earlier than the previous one of
// the same device (FIFO). A sample may be lost (dropout probability).
//
// Link: a device on a serial line cannot deliver before its reply has crossed
// the line, (request + reply bytes) × 10 bits ÷ baud for a polled device, the
// message alone for one that streams. A profile that names its link and a
// constant latency below that wire time is refused.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lauv/model/config_field.hpp"
#include "lauv/model/random_stream.hpp"

namespace lauv::drivers {

/// A latency distribution measured on the real device, read from a
/// histogram file. The file is text, one bin per line: `latency_us count
/// [count ...]`, whitespace separated; further count columns are added
/// (cyclictest -h prints one per thread, and this format reads its output as
/// is); blank lines and lines starting with '#' are ignored (cyclictest's
/// summary lines start with '#'). Latencies are >= 0 and strictly
/// increasing, counts are whole numbers >= 0, at least one count is > 0. A
/// draw returns one of the bin latencies with probability count / total.
/// (Not to be confused with platform::LatencyHistogram, which measures.)
struct LatencyDistribution {
  std::vector<double> latency_s;          // bin latencies, ascending
  std::vector<std::uint64_t> cumulative;  // counts of bins 0..i
  std::uint64_t total() const noexcept { return cumulative.empty() ? 0 : cumulative.back(); }
};

/// Reads a histogram file; a ConfigFileError naming the file and the line.
LatencyDistribution load_latency_distribution(const std::filesystem::path& path);

enum class JitterKind { kNone, kNormal, kUniform, kExponential, kHistogram };
const char* to_string(JitterKind k) noexcept;

enum class LinkMode { kPoll, kStream };

/// The serial line a device talks on (RS-232, RS-485, a UART): 10 bits a
/// byte (start, 8 data, stop).
struct SerialLink {
  double baud = 0.0;
  LinkMode mode = LinkMode::kPoll;
  std::int64_t request_bytes = 0;  // poll: what the driver sends for each sample
  std::int64_t reply_bytes = 0;    // the device's answer (poll) or one message (stream)
  static constexpr const char* key_table = "link";  // docs/drivers.md

  /// The time the bytes of one sample take on the line, s.
  double wire_time_s() const noexcept {
    const std::int64_t bytes = reply_bytes + (mode == LinkMode::kPoll ? request_bytes : 0);
    return baud > 0 ? static_cast<double>(bytes) * 10.0 / baud : 0.0;
  }
};

template <class A>
void serialize(A& a, SerialLink& l) {
  using model::above;
  using model::at_least;
  a.field("baud", l.baud,
          {.unit = "bit/s", .range = above(0), .required = true, .doc = "line speed"});
  a.choice("mode", l.mode, {{"poll", LinkMode::kPoll}, {"stream", LinkMode::kStream}},
           {.doc = "poll: the driver asks and the device answers; stream: the device sends on "
                   "its own"});
  a.field("request_bytes", l.request_bytes,
          {.unit = "bytes", .range = at_least(0), .doc = "poll: the driver's request"});
  a.field("reply_bytes", l.reply_bytes,
          {.unit = "bytes",
           .range = above(0),
           .required = true,
           .doc = "the device's answer (poll), or one output message (stream)"});
  a.rule("request_bytes", [&, given = a.given("request_bytes")](const auto&) -> std::string {
    return given && l.mode == LinkMode::kStream && l.request_bytes > 0
               ? "is for mode poll: a streaming device is not asked"
               : "";
  });
}

/// "" if `latency_s` is at least the wire time of `link`, else why not.
std::string wire_time_problem(double latency_s, const SerialLink& link);

struct TimingProfile {
  double rate_hz = 1.0;
  std::int64_t phase_ticks = 0;  // first sample at this tick, then every period
  double latency_s = 0.0;        // constant part of the latency, ≥ 0
  JitterKind jitter = JitterKind::kNone;
  /// normal: σ (the total latency is resampled until ≥ 0); uniform: width,
  /// jitter in [0, width); exponential: mean. Unused for none and histogram.
  double jitter_s = 0.0;
  std::filesystem::path histogram_file;               // jitter: histogram
  LatencyDistribution histogram;                      // its contents (added to latency_s)
  double dropout = 0.0;                               // probability that a sample is lost, [0, 1]
  std::optional<SerialLink> link;                     // the serial line, if on one
  static constexpr const char* key_table = "timing";  // docs/drivers.md
};

/// The histogram file as a nested file of the device file.
LatencyDistribution read_latency_distribution(const std::filesystem::path& path,
                                              model::ConfigOrigin& origin);
inline void validate_latency_distribution(const LatencyDistribution&, const model::ConfigOrigin&,
                                          const model::ValidationContext&) {}  // checked on reading
inline constexpr model::NestedFile<LatencyDistribution> kLatencyDistributionFile{
    read_latency_distribution, validate_latency_distribution};

/// "" if phase_ticks is within the period of `rate_hz` on ticks of `tick_ns`.
std::string phase_problem(double rate_hz, std::int64_t phase_ticks, std::int64_t tick_ns);

template <class A>
void serialize(A& a, TimingProfile& t) {
  using model::above;
  using model::at_least;
  a.field("rate_hz", t.rate_hz,
          {.unit = "Hz",
           .range = above(0),
           .required = true,
           .whole_ticks = true,
           .either = "period_s",
           .doc = "output rate"});
  a.field("period_s", t.rate_hz,
          {.unit = "s",
           .range = above(0),
           .reciprocal = true,
           .required = true,
           .whole_ticks = true,
           .either = "rate_hz",
           .doc = "or its period"});
  a.field("phase_ticks", t.phase_ticks,
          {.unit = "ticks",
           .range = at_least(0),
           .doc = "first sample at this tick, then every period: spreads the load"});
  a.rule("phase_ticks", [&](const model::ValidationContext& c) {
    return phase_problem(t.rate_hz, t.phase_ticks, c.tick_period_ns);
  });
  a.field("latency_s", t.latency_s,
          {.unit = "s", .range = at_least(0), .doc = "constant part of the latency"});
  a.rule("latency_s", [&](const auto&) -> std::string {
    return t.link ? wire_time_problem(t.latency_s, *t.link) : "";
  });
  a.choice("jitter", t.jitter,
           {{"none", JitterKind::kNone},
            {"normal", JitterKind::kNormal},
            {"uniform", JitterKind::kUniform},
            {"exponential", JitterKind::kExponential},
            {"histogram", JitterKind::kHistogram}},
           {.doc = "the latency's random part"});
  a.field("jitter_s", t.jitter_s,
          {.unit = "s",
           .range = at_least(0),
           .doc = "normal: σ (total truncated at 0); uniform: width; exponential: mean"});
  a.rule("jitter_s", [&, given = a.given("jitter_s")](const auto&) -> std::string {
    if (!given || t.jitter == JitterKind::kNormal || t.jitter == JitterKind::kUniform ||
        t.jitter == JitterKind::kExponential)
      return "";
    return std::string("is for jitter normal, uniform or exponential (jitter is ") +
           to_string(t.jitter) + ")";
  });
  a.file(
      "histogram", t.histogram_file, t.histogram, kLatencyDistributionFile,
      {.what = "latency histogram",
       .doc =
           "for jitter histogram: `latency_us count...` (cyclictest -h), relative to this file"});
  a.rule("histogram", [&](const auto&) -> std::string {
    if (t.jitter == JitterKind::kHistogram && t.histogram_file.empty())
      return "jitter histogram needs a histogram file";
    if (t.jitter != JitterKind::kHistogram && !t.histogram_file.empty())
      return std::string("is for jitter: histogram (jitter is ") + to_string(t.jitter) + ")";
    return "";
  });
  a.field("dropout", t.dropout,
          {.range = model::kProbability, .doc = "probability that a sample is lost"});
  a.section(
      "link", t.link,
      {.doc = "the serial line it talks on: the latency cannot be shorter than its bytes take"});
}

class TimingModel {
 public:
  struct Release {
    bool dropped = false;
    std::int64_t release_ns = 0;
  };

  /// Throws std::invalid_argument if the rate is not a whole number of
  /// ticks (a validated profile's is).
  TimingModel(const TimingProfile& profile, std::int64_t tick_period_ns);

  std::int64_t period_ticks() const noexcept { return period_ticks_; }
  std::int64_t period_ns() const noexcept { return period_ticks_ * tick_period_ns_; }
  double rate_hz() const noexcept;
  bool due(std::int64_t tick) const noexcept;

  /// Whether the sample taken at `sample_time_ns` is lost and, if not, when
  /// it leaves the device. Draws one uniform (dropout) and the latency,
  /// whether or not the sample is dropped.
  Release draw_release(std::int64_t sample_time_ns, model::RandomStream& random) noexcept;
  /// The same in two halves, for a sample whose time is known only after the
  /// draw (or that makes no message): draw() takes the random numbers,
  /// place() the release of a kept one, in order behind the previous release.
  struct Draw {
    bool dropped = false;
    double latency_s = 0.0;
  };
  Draw draw(model::RandomStream& random) noexcept;
  std::int64_t place(std::int64_t sample_time_ns, double latency_s) noexcept;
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
