// Angle wrapping shared by the sensor drivers (private to drivers/).
#pragma once

#include <cmath>
#include <numbers>

namespace lauv::drivers {

/// a wrapped to [0, 2π).
inline double wrap_two_pi(double a) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double w = std::fmod(a, kTwoPi);
  if (w < 0.0)
    w += kTwoPi;
  return w >= kTwoPi ? 0.0 : w;  // fmod of a tiny negative number + 2π rounds to 2π
}

/// a wrapped to [−π, π).
inline double wrap_pi(double a) noexcept {
  return wrap_two_pi(a + std::numbers::pi) - std::numbers::pi;
}

}  // namespace lauv::drivers
