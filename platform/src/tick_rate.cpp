#include "lauv/platform/tick_rate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lauv::platform {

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
    problem << "not a whole number of " << tick_s * 1e3 << " ms ticks (" << ticks
            << " ticks); use a rate that divides " << 1.0 / tick_s << " Hz, e.g. "
            << 1.0 / (tick_s * std::max(1.0, std::floor(ticks))) << " Hz";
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
