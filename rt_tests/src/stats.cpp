#include "lauv/rt_tests/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace lauv::rt_tests {
namespace {

std::uint64_t rank_of(double p, std::uint64_t n) {
  const auto r = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(n)));
  return std::max<std::uint64_t>(1, std::min(r, n));
}

// "12.5us" -> 12.5; nullopt unless it ends in "us".
std::optional<double> microseconds(const std::string& word) {
  if (word.size() < 3 || word.compare(word.size() - 2, 2, "us") != 0)
    return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(word.substr(0, word.size() - 2), &used);
    if (used != word.size() - 2 || !std::isfinite(v))
      return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

nlohmann::json Stats::to_json() const {
  return {{"samples", samples}, {"min", min},   {"mean", mean}, {"p50", p50},
          {"p99", p99},         {"p999", p999}, {"max", max}};
}

Stats stats_of_samples(std::vector<double> us) {
  Stats s;
  if (us.empty())
    return s;
  std::sort(us.begin(), us.end());
  const std::uint64_t n = us.size();
  s.samples = n;
  s.min = us.front();
  s.max = us.back();
  s.mean = std::accumulate(us.begin(), us.end(), 0.0) / static_cast<double>(n);
  s.p50 = us[rank_of(0.50, n) - 1];
  s.p99 = us[rank_of(0.99, n) - 1];
  s.p999 = us[rank_of(0.999, n) - 1];
  return s;
}

Stats stats_of_bins(const std::vector<std::uint64_t>& bins, std::uint64_t overflow, double min,
                    double mean, double max) {
  Stats s;
  const std::uint64_t n = std::accumulate(bins.begin(), bins.end(), std::uint64_t{0}) + overflow;
  if (n == 0)
    return s;
  s.samples = n;
  s.min = min;
  s.mean = mean;
  s.max = max;
  auto pct = [&](double p) {
    const std::uint64_t r = rank_of(p, n);
    std::uint64_t cum = 0;
    for (std::size_t i = 0; i < bins.size(); ++i) {
      cum += bins[i];
      if (cum >= r)
        return std::min(static_cast<double>(i + 1), max);  // an edge above the max says nothing
    }
    return max;
  };
  s.p50 = pct(0.50);
  s.p99 = pct(0.99);
  s.p999 = pct(0.999);
  return s;
}

nlohmann::json ratio_json(const Stats& a, const Stats& b) {
  auto r = [](double x, double y) -> nlohmann::json {
    if (y == 0.0)
      return nullptr;
    return x / y;
  };
  return {{"p99", r(a.p99, b.p99)}, {"p999", r(a.p999, b.p999)}, {"max", r(a.max, b.max)}};
}

Stats CyclictestHistogram::stats() const {
  return stats_of_bins(bins, overflows, min, avg, max);
}

std::optional<CyclictestHistogram> parse_cyclictest_histogram(const std::string& text,
                                                              std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<CyclictestHistogram> {
    if (error)
      *error = why;
    return std::nullopt;
  };
  CyclictestHistogram h;
  bool header = false, total = false, mn = false, avg = false, mx = false, ovf = false;
  std::istringstream in(text);
  std::string line;
  auto first_number = [](const std::string& rest, double& out) {
    std::istringstream s(rest);
    return static_cast<bool>(s >> out);
  };
  while (std::getline(in, line)) {
    if (line.rfind("# Histogram", 0) == 0 && line.size() == 11) {
      header = true;
      continue;
    }
    double v = 0;
    auto key = [&](const char* k, bool& seen) {
      const std::string prefix = k;
      if (line.rfind(prefix, 0) != 0)
        return false;
      seen = first_number(line.substr(prefix.size()), v);
      return true;
    };
    if (key("# Total:", total)) {
      h.total = static_cast<std::uint64_t>(v);
    } else if (key("# Min Latencies:", mn)) {
      h.min = v;
    } else if (key("# Avg Latencies:", avg)) {
      h.avg = v;
    } else if (key("# Max Latencies:", mx)) {
      h.max = v;
    } else if (key("# Histogram Overflows:", ovf)) {
      h.overflows = static_cast<std::uint64_t>(v);
    } else if (header && !line.empty() && line[0] != '#') {
      std::istringstream s(line);
      long long bin = -1;
      unsigned long long count = 0;
      if (!(s >> bin >> count) || bin < 0 || bin > 1'000'000)
        return fail("malformed histogram line '" + line + "'");
      if (h.bins.size() <= static_cast<std::size_t>(bin))
        h.bins.resize(static_cast<std::size_t>(bin) + 1, 0);
      h.bins[static_cast<std::size_t>(bin)] = count;
    }
  }
  if (!header)
    return fail("no '# Histogram' line: not cyclictest -h output");
  if (!(total && mn && avg && mx && ovf))
    return fail("cyclictest summary lines (# Total/Min/Avg/Max/Histogram Overflows) missing");
  return h;
}

std::optional<Stats> parse_ddsperf_ping(const std::string& text, std::string* error) {
  struct Second {
    std::uint64_t cnt;
    double mean, min, p50, p99, max;
  };
  std::vector<Second> seconds;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<std::string> w;
    for (std::string x; s >> x;)
      w.push_back(x);
    Second sec{};
    int found = 0;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      const std::string& k = w[i];
      if (k == "cnt") {
        try {
          sec.cnt = std::stoull(w[i + 1]);
          found |= 1;
        } catch (const std::exception&) {
        }
        continue;
      }
      const auto v = microseconds(w[i + 1]);
      if (!v)
        continue;
      if (k == "mean") {
        sec.mean = *v;
        found |= 2;
      } else if (k == "min") {
        sec.min = *v;
        found |= 4;
      } else if (k == "50%") {
        sec.p50 = *v;
        found |= 8;
      } else if (k == "99%") {
        sec.p99 = *v;
        found |= 16;
      } else if (k == "max") {
        sec.max = *v;
        found |= 32;
      }
    }
    if (found == 63 && sec.cnt > 0)
      seconds.push_back(sec);
  }
  if (seconds.empty()) {
    if (error)
      *error = "no ddsperf latency line (mean/min/50%/99%/max/cnt) in the output";
    return std::nullopt;
  }
  Stats st;
  double weighted = 0;
  st.min = seconds.front().min;
  for (const Second& sec : seconds) {
    st.samples += sec.cnt;
    weighted += sec.mean * static_cast<double>(sec.cnt);
    st.min = std::min(st.min, sec.min);
    st.max = std::max(st.max, sec.max);
    st.p99 = std::max(st.p99, sec.p99);
  }
  st.mean = weighted / static_cast<double>(st.samples);
  st.p999 = st.p99;
  std::vector<Second> by_median = seconds;
  std::sort(by_median.begin(), by_median.end(),
            [](const Second& a, const Second& b) { return a.p50 < b.p50; });
  const std::uint64_t half = rank_of(0.5, st.samples);
  std::uint64_t cum = 0;
  for (const Second& sec : by_median) {
    cum += sec.cnt;
    if (cum >= half) {
      st.p50 = sec.p50;
      break;
    }
  }
  return st;
}

}  // namespace lauv::rt_tests
