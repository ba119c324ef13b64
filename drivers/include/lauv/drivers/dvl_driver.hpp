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

namespace lauv::drivers {

struct DvlProfile {
  TimingProfile timing;
  double min_altitude_m = 0.3;
  double max_altitude_m = 110.0;
  NoiseProfile velocity;  // per axis, m/s
  NoiseProfile altitude;  // m
};

class DvlDriver final : public SampledSensor {
 public:
  DvlDriver(const DvlProfile& profile, const SensorSetup& setup);

 private:
  std::int64_t measure(const SensorContext& ctx, OutgoingSample& out) noexcept override;

  DvlProfile profile_;
  std::array<NoiseChannel, 3> velocity_;
  NoiseChannel altitude_;
};

}  // namespace lauv::drivers
