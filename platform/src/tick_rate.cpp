#include "lauv/platform/tick_rate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lauv::platform {

namespace {

// `rate` as the messages print it (6 significant digits).
std::string printed(double rate) {
  std::ostringstream s;
  s << rate;
  return s.str();
}

// Whether the rate as printed is itself a whole number of ticks: a
// suggestion must pass when it is typed back.
bool exact_when_printed(double rate, double tick_s) {
  const double typed = std::stod(printed(rate));
  const double ticks = 1.0 / (typed * tick_s);
  return std::abs(ticks - std::round(ticks)) <= 1e-9 * std::round(ticks);
}

}  // namespace

std::string nearest_whole_tick_rates(double rate_hz, Duration tick_period) {
  const double tick_s = static_cast<double>(tick_period.count()) * 1e-9;
  if (!(tick_s > 0.0) || !(rate_hz > 0.0) || !std::isfinite(rate_hz))
    return "";
  const double ticks = 1.0 / (rate_hz * tick_s);
  if (ticks > 1e9)
    return "";
  // The whole tick counts below and above, widened until each side has a
  // rate that prints exactly (100 Hz / 33 = 3.0303... does not; / 25 = 4 does).
  std::string below, above;
  const auto n0 = static_cast<std::int64_t>(std::floor(ticks));
  for (std::int64_t n = std::max<std::int64_t>(n0 + 1, 1); n <= n0 + 1000 && below.empty(); ++n) {
    const double r = 1.0 / (static_cast<double>(n) * tick_s);
    if (exact_when_printed(r, tick_s))
      below = printed(r) + " Hz (" + std::to_string(n) + " ticks)";
  }
  for (std::int64_t n = n0; n >= 1 && n > n0 - 1000 && above.empty(); --n) {
    const double r = 1.0 / (static_cast<double>(n) * tick_s);
    if (exact_when_printed(r, tick_s))
      above = printed(r) + " Hz (" + std::to_string(n) + " ticks)";
  }
  if (below.empty())
    return above;
  if (above.empty())
    return below;
  return below + " or " + above;
}

TickRate tick_rate(double rate_hz, Duration tick_period) {
  const double tick_s = static_cast<double>(tick_period.count()) * 1e-9;
  if (!(tick_s > 0.0))
    return {0, "the loop period must be > 0"};
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    return {0, "the rate must be > 0 Hz"};
  const double ticks = 1.0 / (rate_hz * tick_s);
  const double whole = std::round(ticks);
  std::ostringstream problem;
  problem << rate_hz << " Hz is ";
  if (ticks < 1.0 - 1e-9) {
    problem << "faster than the loop (" << 1.0 / tick_s << " Hz)";
    return {0, problem.str()};
  }
  if (std::abs(ticks - whole) > 1e-9 * whole || whole > 1e12) {
    problem << "not a whole number of " << tick_s * 1e3 << " ms ticks (" << ticks << " ticks)";
    const std::string near = nearest_whole_tick_rates(rate_hz, tick_period);
    if (!near.empty())
      problem << "; the nearest rates that are: " << near;
    return {0, problem.str()};
  }
  return {static_cast<std::int64_t>(whole), ""};
}

std::int64_t ticks_per_event(double rate_hz, Duration tick_period) {
  const TickRate r = tick_rate(rate_hz, tick_period);
  if (!r.ok())
    throw std::invalid_argument("unvalidated rate: " + r.problem);
  return r.ticks;
}

}  // namespace lauv::platform
