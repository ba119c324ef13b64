// Rates on a fixed-period loop. Everything periodic in lauvsim (a sensor, the
// ground truth, the sim clock, the actuator feedback) happens on loop ticks,
// so its rate must be a whole number of ticks: 3 Hz on a 100 Hz loop is not
// rounded to 3.03 Hz, because a rounded rate is a different device. This is
// the one place that rule is written; the configuration check reports its
// problem at the key, and the runtime code that needs the tick count takes it
// from here once the configuration has been validated.
#pragma once

#include <cstdint>
#include <string>

#include "lauv/platform/clock.hpp"

namespace lauv::platform {

struct TickRate {
  std::int64_t ticks = 0;  // ticks between two events; 0 if the rate is not usable
  std::string problem;     // why not ("" when usable), with a rate that would be
  bool ok() const noexcept { return problem.empty(); }
};

/// The ticks of `tick_period` between two events at `rate_hz`, or why that is
/// not a whole number (not positive, faster than the loop, a fraction).
TickRate tick_rate(double rate_hz, Duration tick_period);

/// The whole-tick rates nearest to `rate_hz` below and above it, each as it
/// can be typed back ("2.5 Hz (40 ticks) or 3.125 Hz (32 ticks)" for 3 Hz at
/// 100 Hz); "" if none.
std::string nearest_whole_tick_rates(double rate_hz, Duration tick_period);

/// The ticks of a rate already validated; throws std::invalid_argument with
/// the problem otherwise (a rate that reached the runtime unchecked is a bug).
std::int64_t ticks_per_event(double rate_hz, Duration tick_period);

}  // namespace lauv::platform
