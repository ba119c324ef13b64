// The Doppler velocity log (a 600 kHz–1 MHz class DVL on the LAUV), at the CB
// with its axes along the body axes. Bottom lock needs a seabed and the
// altitude above it (seabed depth − depth, vertical) within
// [min_altitude_m, max_altitude_m]. With lock it reports the velocity over
// ground in body axes (the linear part of ν, which is relative to the Earth,
// not to the water) and the altitude, each with noise; without lock
// bottom_lock = false and zeros.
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
  NoiseProfile velocity;  // per axis, m/s
  NoiseProfile altitude;  // m
};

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
  a.section("velocity", p.velocity, {.doc = "per axis, m/s over ground"});
  a.section("altitude", p.altitude, {.doc = "m"});
}

class DvlDriver final : public SensorOf<lauv_msg_Dvl> {
 public:
  DvlDriver(const DvlProfile& profile, const SensorSetup& setup);

  /// What the DVL reports without bottom lock (header kept): no lock, no
  /// velocity, altitude 0.
  static void without_lock(lauv_msg_Dvl& m) noexcept;

 private:
  std::int64_t measure(const SensorContext& ctx, lauv_msg_Dvl& m) noexcept override;

  DvlProfile profile_;
  std::array<NoiseChannel, 3> velocity_;
  NoiseChannel altitude_;
};

}  // namespace lauv::drivers
