// The Doppler velocity log (a 600 kHz–1 MHz class DVL on the LAUV), at the CB
// with its axes along the body axes. Four beams in a Janus X: each tilted
// `beam_angle_deg` from the body's +z, at azimuths 45°, 135°, 225° and 315°
// from +x. Each beam ranges to the seabed (or an obstacle) along its
// direction (model::Environment::echo_range); a beam has a return when its
// range times cos(beam angle) is within [min_altitude_m, max_altitude_m].
// Bottom lock needs three beams with a return (the three-beam solution).
// With lock it reports the velocity over ground in body axes (the linear part
// of ν, which is relative to the Earth, not to the water), with noise, and the
// altitude: the mean of the returning beams' ranges times cos(beam angle),
// so a sloping seabed and the vehicle's attitude show in it as on the real
// device. Without lock bottom_lock = false and zeros; beam ranges without a
// return are 0.
#pragma once

#include <array>

#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/msg/sensors.h"

namespace lauv::drivers {

struct DvlProfile {
  TimingProfile timing;
  double min_altitude_m = 0.3;
  double max_altitude_m = 110.0;
  double beam_angle_deg = 30.0;  // each beam's tilt from the body's +z
  NoiseProfile velocity;         // per axis, m/s
  NoiseProfile altitude;         // each beam's range, m
};

inline constexpr int kDvlBeams = 4;

template <class A>
void serialize(A& a, DvlProfile& p) {
  a.section("timing", p.timing, {.required = true});
  a.field("min_altitude_m", p.min_altitude_m,
          {.unit = "m", .range = model::at_least(0), .doc = "bottom lock from this altitude"});
  a.field("max_altitude_m", p.max_altitude_m,
          {.unit = "m", .infinity = true, .doc = "up to this altitude; > min_altitude_m"});
  a.rule("max_altitude_m", [&](const auto&) {
    return range_window_problem(p.min_altitude_m, p.max_altitude_m, "min_altitude_m");
  });
  a.field("beam_angle_deg", p.beam_angle_deg,
          {.unit = "deg",
           .range = model::between(0, 60),
           .doc = "each beam's tilt from body +z (Janus X at 45° + k 90° azimuth)"});
  a.section("velocity", p.velocity, {.doc = "per axis, m/s over ground"});
  a.section("altitude", p.altitude, {.doc = "each beam's range, m"});
}

class DvlDriver final : public SensorOf<lauv_msg_Dvl> {
 public:
  DvlDriver(const DvlProfile& profile, const SensorSetup& setup);

  /// What the DVL reports with no return at all (header kept; a fault's
  /// lost lock): no lock, no velocity, altitude and beam ranges 0.
  static void without_lock(lauv_msg_Dvl& m) noexcept;

 private:
  std::int64_t measure(const SensorContext& ctx, lauv_msg_Dvl& m) noexcept override;

  DvlProfile profile_;
  std::array<NoiseChannel, 3> velocity_;
  std::array<NoiseChannel, kDvlBeams> beam_;
  std::array<model::Vector3, kDvlBeams> beam_body_;  // unit directions
  double cos_beam_;
};

}  // namespace lauv::drivers
