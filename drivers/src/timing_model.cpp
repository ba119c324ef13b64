#include "lauv/drivers/timing_model.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string_view>

#include "lauv/model/yaml_reader.hpp"
#include "lauv/platform/tick_rate.hpp"

namespace lauv::drivers {
namespace {

using model::ConfigFileError;

// Whitespace-separated fields of a line.
std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
      ++i;
    if (i > start)
      out.push_back(line.substr(start, i - start));
  }
  return out;
}

}  // namespace

LatencyDistribution load_latency_distribution(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text = model::read_config_file(path, "latency histogram");
  LatencyDistribution h;
  std::uint64_t total = 0;
  int line_no = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const std::vector<std::string_view> f = fields_of(line);
    if (f.empty() || f[0].front() == '#')
      continue;
    if (f.size() < 2) {
      throw ConfigFileError(file, line_no, "",
                            "expected 'latency_us count [count ...]', got '" + line + "'");
    }
    double us = 0.0;
    const auto [end, ec] = std::from_chars(f[0].data(), f[0].data() + f[0].size(), us);
    if (ec != std::errc() || end != f[0].data() + f[0].size() || !std::isfinite(us) || us < 0.0) {
      throw ConfigFileError(
          file, line_no, "",
          "the latency must be a number of microseconds >= 0, got '" + std::string(f[0]) + "'");
    }
    if (!h.latency_s.empty() && us * 1e-6 <= h.latency_s.back()) {
      throw ConfigFileError(file, line_no, "", "latencies must be strictly increasing");
    }
    std::uint64_t count = 0;
    for (std::size_t i = 1; i < f.size(); ++i) {
      std::uint64_t c = 0;
      const auto [cend, cec] = std::from_chars(f[i].data(), f[i].data() + f[i].size(), c);
      if (cec != std::errc() || cend != f[i].data() + f[i].size()) {
        throw ConfigFileError(
            file, line_no, "",
            "a count must be a whole number >= 0, got '" + std::string(f[i]) + "'");
      }
      count += c;
    }
    total += count;
    if (total > (std::uint64_t{1} << 53)) {
      throw ConfigFileError(file, line_no, "", "the counts add up to more than 2^53");
    }
    h.latency_s.push_back(us * 1e-6);
    h.cumulative.push_back(total);
  }
  if (total == 0) {
    throw ConfigFileError(file, 0, "",
                          "the histogram has no counts (expected lines 'latency_us count')");
  }
  return h;
}

LatencyDistribution read_latency_distribution(const std::filesystem::path& path,
                                              model::ConfigOrigin& origin) {
  origin.file = path.string();
  return load_latency_distribution(path);
}

const char* to_string(JitterKind k) noexcept {
  switch (k) {
    case JitterKind::kNone:
      return "none";
    case JitterKind::kNormal:
      return "normal";
    case JitterKind::kUniform:
      return "uniform";
    case JitterKind::kExponential:
      return "exponential";
    case JitterKind::kHistogram:
      return "histogram";
  }
  return "?";
}

std::string wire_time_problem(double latency_s, const SerialLink& link) {
  const double wire = link.wire_time_s();
  if (latency_s >= wire)
    return "";
  const std::int64_t bytes =
      link.reply_bytes + (link.mode == LinkMode::kPoll ? link.request_bytes : 0);
  char text[256];
  std::snprintf(text, sizeof text,
                "is %g s, shorter than the wire time of its serial link, %.3g s (%lld bytes x 10 "
                "bits at %g baud): a sample cannot arrive before its bytes have crossed the line",
                latency_s, wire, static_cast<long long>(bytes), link.baud);
  return text;
}

std::string phase_problem(double rate_hz, std::int64_t phase_ticks, std::int64_t tick_ns) {
  const platform::TickRate r = platform::tick_rate(rate_hz, platform::Duration{tick_ns});
  if (!r.ok() || (phase_ticks >= 0 && phase_ticks < r.ticks))
    return "";  // a bad rate is reported at the rate
  return "must be in [0, " + std::to_string(r.ticks) + ") (the ticks between two samples), got " +
         std::to_string(phase_ticks);
}

TimingModel::TimingModel(const TimingProfile& profile, std::int64_t tick_period_ns)
    : profile_(profile),
      tick_period_ns_(tick_period_ns),
      period_ticks_(platform::ticks_per_event(profile.rate_hz, platform::Duration{tick_period_ns})),
      last_release_ns_(std::numeric_limits<std::int64_t>::min()) {}

double TimingModel::rate_hz() const noexcept {
  return 1e9 / static_cast<double>(period_ticks_ * tick_period_ns_);
}

bool TimingModel::due(std::int64_t tick) const noexcept {
  return tick >= profile_.phase_ticks && (tick - profile_.phase_ticks) % period_ticks_ == 0;
}

double TimingModel::draw_latency_s(model::RandomStream& random) noexcept {
  const double base = profile_.latency_s;
  switch (profile_.jitter) {
    case JitterKind::kNone:
      return base;
    case JitterKind::kNormal: {
      // Truncated normal by rejection: with base ≥ 0 each try is accepted with
      // probability ≥ 1/2, so the bound is never reached in practice.
      for (int i = 0; i < 64; ++i) {
        const double l = base + profile_.jitter_s * random.normal();
        if (l >= 0.0)
          return l;
      }
      return base;
    }
    case JitterKind::kUniform:
      return base + profile_.jitter_s * random.uniform();
    case JitterKind::kExponential:
      return base - profile_.jitter_s * std::log(1.0 - random.uniform());
    case JitterKind::kHistogram: {
      const auto& h = profile_.histogram;
      if (h.total() == 0)
        return base;
      const auto k = static_cast<std::uint64_t>(random.uniform() * static_cast<double>(h.total()));
      const auto it = std::upper_bound(h.cumulative.begin(), h.cumulative.end(), k);
      const auto i = static_cast<std::size_t>(it - h.cumulative.begin());
      return base + h.latency_s[std::min(i, h.latency_s.size() - 1)];
    }
  }
  return base;
}

TimingModel::Draw TimingModel::draw(model::RandomStream& random) noexcept {
  const bool dropped = random.uniform() < profile_.dropout;
  const double latency = draw_latency_s(random);
  return {dropped, latency};
}

std::int64_t TimingModel::place(std::int64_t sample_time_ns, double latency_s) noexcept {
  const std::int64_t release =
      std::max<std::int64_t>(sample_time_ns + std::llround(latency_s * 1e9), last_release_ns_);
  last_release_ns_ = release;
  return release;
}

TimingModel::Release TimingModel::draw_release(std::int64_t sample_time_ns,
                                               model::RandomStream& random) noexcept {
  const Draw d = draw(random);
  if (d.dropped)
    return {true, 0};
  return {false, place(sample_time_ns, d.latency_s)};
}

}  // namespace lauv::drivers
