// Shared pieces of the sensor driver tests: a sink that keeps every sample, a
// truth (state, acceleration, vehicle and environment) to sample, and the
// meridian arc length, an independent way to place a point north of another.
#pragma once

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "lauv/drivers/outgoing_sample.hpp"
#include "lauv/drivers/sensor_context.hpp"
#include "lauv/model/environment.hpp"
#include "lauv/model/types.hpp"
#include "lauv/model/vehicle_params.hpp"

namespace lauv::drivers::testing {

inline constexpr std::int64_t kTickNs = 10'000'000;  // 100 Hz
inline constexpr double kG = 9.81;
inline constexpr double kRho = 1000.0;
inline constexpr double kDeg = std::numbers::pi / 180.0;

struct VectorSink final : SampleSink {
  std::vector<OutgoingSample> samples;
  VectorSink() { samples.reserve(100000); }
  bool push(const OutgoingSample& s) noexcept override {
    if (samples.size() == samples.capacity())
      return false;  // never grows: the allocation test counts allocations in sample()
    samples.push_back(s);
    return true;
  }
};

/// One vehicle's truth, as the step leaves it.
struct Truth {
  model::VehicleState state;
  model::Vector6 acceleration = model::Vector6::Zero();
  model::VehicleParams params;
  model::Environment environment;

  explicit Truth(double seabed_depth = std::numeric_limits<double>::infinity())
      : environment(make_env(seabed_depth), 0) {
    params.water_density = kRho;
    params.gravity = kG;
  }
  SensorContext at(std::int64_t tick, const char* name = "v") const {
    SensorContext c;
    c.tick = tick;
    c.sim_time_ns = tick * kTickNs;
    c.period_ns = kTickNs;
    c.vehicle_name = name;
    c.state = &state;
    c.acceleration = &acceleration;
    c.params = &params;
    c.environment = &environment;
    return c;
  }
  void set_euler(double roll, double pitch, double yaw) {
    state.attitude = model::quaternion_from_euler(roll, pitch, yaw);
  }

 private:
  static model::EnvironmentParams make_env(double seabed) {
    model::EnvironmentParams p;
    p.seabed_depth = seabed;
    return p;
  }
};

// WGS-84, from its defining constants (not from geodetic.hpp).
inline constexpr double kA = 6378137.0;
inline constexpr double kF = 1.0 / 298.257223563;
inline constexpr double kE2 = kF * (2.0 - kF);

/// Meridian radius of curvature ρ(φ) = a(1 − e²) / (1 − e² sin²φ)^(3/2).
inline double meridian_radius(double lat) {
  const double s = std::sin(lat);
  return kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s * s, 1.5);
}

/// Meridian arc length from lat0 to lat1 (rad), Simpson's rule on 2000 panels.
inline double meridian_arc(double lat0, double lat1) {
  const int n = 2000;
  const double h = (lat1 - lat0) / n;
  double sum = meridian_radius(lat0) + meridian_radius(lat1);
  for (int i = 1; i < n; ++i)
    sum += (i % 2 ? 4.0 : 2.0) * meridian_radius(lat0 + i * h);
  return sum * h / 3.0;
}

/// Latitude (deg) `distance` metres north of lat0_deg along the meridian (Newton on the arc).
inline double latitude_north_of(double lat0_deg, double distance) {
  const double lat0 = lat0_deg * kDeg;
  double lat = lat0 + distance / meridian_radius(lat0);
  for (int i = 0; i < 8; ++i)
    lat -= (meridian_arc(lat0, lat) - distance) / meridian_radius(lat);
  return lat / kDeg;
}

}  // namespace lauv::drivers::testing
