#include "lauv/fit/timing_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace lauv::fit {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

/// Nearest-rank percentile of sorted values.
std::int64_t percentile(const std::vector<std::int64_t>& sorted, double p) {
  const auto n = static_cast<double>(sorted.size());
  auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * n));
  rank = std::clamp<std::size_t>(rank, 1, sorted.size());
  return sorted[rank - 1];
}

/// Seconds, exactly as a decimal of ns (0.02, 0.0105, 2).
std::string seconds(std::int64_t ns) {
  std::ostringstream s;
  s << ns / kNsPerS;
  std::int64_t frac = ns % kNsPerS;
  if (frac != 0) {
    std::string digits = std::to_string(frac);
    digits.insert(0, 9 - digits.size(), '0');
    while (digits.back() == '0')
      digits.pop_back();
    s << "." << digits;
  }
  return s.str();
}

}  // namespace

TimingFit fit_timing(std::vector<TimedSample> samples, std::int64_t loop_period_ns) {
  if (loop_period_ns <= 0)
    throw std::invalid_argument("fit_timing: the loop period must be > 0");
  if (samples.size() < 2)
    throw std::invalid_argument("fit_timing: " + std::to_string(samples.size()) +
                                " samples, at least 2 are needed for a rate");
  TimingFit f;
  f.received = samples.size();
  // Stamps from an untrusted file: far enough from the int64 limits that
  // their differences and the arithmetic below cannot overflow (±146 years).
  for (const TimedSample& s : samples) {
    if (s.stamp_ns > kMaxStampNs || s.stamp_ns < -kMaxStampNs ||
        (s.hand_over_ns && (*s.hand_over_ns > kMaxStampNs || *s.hand_over_ns < -kMaxStampNs)))
      throw std::invalid_argument("fit_timing: a stamp beyond ±2^62 ns");
  }

  // Transport losses and duplicates from the writer's sequence numbers.
  std::vector<std::uint64_t> seqs;
  seqs.reserve(samples.size());
  for (const TimedSample& s : samples)
    seqs.push_back(s.seq);
  std::sort(seqs.begin(), seqs.end());
  for (std::size_t i = 1; i < seqs.size(); ++i) {
    if (seqs[i] == seqs[i - 1])
      ++f.duplicates;
    else
      f.transport_lost += seqs[i] - seqs[i - 1] - 1;
  }

  std::sort(samples.begin(), samples.end(),
            [](const auto& a, const auto& b) { return a.stamp_ns < b.stamp_ns; });
  std::map<std::int64_t, std::uint64_t> differences;
  std::vector<std::int64_t> positive;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const std::int64_t d = samples[i].stamp_ns - samples[i - 1].stamp_ns;
    if (d > 0) {
      ++differences[d];
      positive.push_back(d);
    }
  }
  if (positive.empty())
    throw std::invalid_argument("fit_timing: every sample has the same stamp");
  const auto most = std::max_element(differences.begin(), differences.end(),
                                     [](auto& a, auto& b) { return a.second < b.second; });
  f.period_ns = most->first;
  f.period_share = static_cast<double>(most->second) / static_cast<double>(positive.size());
  if (f.period_share < 0.5) {
    std::nth_element(positive.begin(), positive.begin() + positive.size() / 2, positive.end());
    const std::int64_t median = positive[positive.size() / 2];
    const std::int64_t ticks =
        std::max<std::int64_t>(1, (median + loop_period_ns / 2) / loop_period_ns);
    f.period_ns = ticks * loop_period_ns;
    f.period_estimated = true;
  }

  const std::int64_t first = samples.front().stamp_ns, last = samples.back().stamp_ns;
  f.phase_ns = ((first % f.period_ns) + f.period_ns) % f.period_ns;
  if (f.phase_ns % loop_period_ns == 0)
    f.phase_ticks = f.phase_ns / loop_period_ns;
  f.expected = static_cast<std::uint64_t>((last - first + f.period_ns / 2) / f.period_ns + 1);
  // A device sample is a stamp: the LBL's report has a message per
  // transponder heard, all with the report's stamp.
  for (std::size_t i = 0; i < samples.size(); ++i)
    f.stamps += i == 0 || samples[i].stamp_ns != samples[i - 1].stamp_ns ? 1 : 0;
  const std::uint64_t messages = f.received - f.duplicates;
  const double delivered = messages > f.stamps
                               ? static_cast<double>(f.stamps)  // several messages per sample
                               : static_cast<double>(messages + f.transport_lost);
  f.dropout = std::clamp(1.0 - delivered / static_cast<double>(f.expected), 0.0, 1.0);

  std::vector<std::int64_t> latencies;
  for (const TimedSample& s : samples) {
    if (!s.hand_over_ns)
      continue;
    const std::int64_t l = *s.hand_over_ns - s.stamp_ns;
    if (l < 0)
      ++f.latency.negative;
    else
      latencies.push_back(l);
  }
  LatencySummary& L = f.latency;
  L.count = latencies.size();
  if (!latencies.empty()) {
    std::sort(latencies.begin(), latencies.end());
    L.min_ns = latencies.front();
    L.max_ns = latencies.back();
    L.p50_ns = percentile(latencies, 50);
    L.p99_ns = percentile(latencies, 99);
    L.base_us = L.min_ns / 1000;
    for (std::int64_t l : latencies)
      ++L.bins[(l - L.base_us * 1000 + 500) / 1000];  // to the nearest µs
  }
  return f;
}

void write_latency_histogram(std::ostream& out, const LatencySummary& latency,
                             const std::string& comment) {
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);)
    out << "# " << line << "\n";
  out << "# latency_us count: the latency above latency_s = " << seconds(latency.base_us * 1000)
      << " s, " << latency.count << " samples\n";
  for (const auto& [us, n] : latency.bins)
    out << us << " " << n << "\n";
}

std::string timing_yaml(const TimingFit& fit, int indent, const std::string& histogram_path,
                        bool sim_stamps) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::ostringstream y;
  y << pad << "timing:\n";
  if (kNsPerS % fit.period_ns == 0)
    y << pad << "  rate_hz: " << kNsPerS / fit.period_ns;
  else
    y << pad << "  period_s: " << seconds(fit.period_ns);
  y << (fit.period_estimated ? "  # estimated: the stamps are not exactly periodic" : "") << "\n";
  if (!sim_stamps)
    y << pad << "  phase_ticks: 0  # wall-clock stamps: the phase is the simulator's to choose\n";
  else if (fit.phase_ticks)
    y << pad << "  phase_ticks: " << *fit.phase_ticks << "\n";
  else
    y << pad << "  phase_ticks: 0  # the first stamp is " << seconds(fit.phase_ns)
      << " s into the period, not whole loop ticks\n";
  y << pad << "  latency_s: " << seconds(fit.latency.base_us * 1000) << "\n";
  if (fit.latency.count == 0) {
    y << pad << "  jitter: none  # no sample's hand-over could be placed: latency unknown\n";
  } else if (fit.latency.bins.size() > 1) {
    y << pad << "  jitter: histogram\n";
    y << pad << "  histogram: " << histogram_path << "\n";
  } else {
    y << pad << "  jitter: none\n";
  }
  std::ostringstream d;
  d << std::setprecision(4) << fit.dropout;
  y << pad << "  dropout: " << d.str() << "\n";
  return y.str();
}

}  // namespace lauv::fit
