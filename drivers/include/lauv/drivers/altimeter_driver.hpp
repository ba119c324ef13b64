// The echo-sounder altimeter (an Imagenex-class single-beam sounder on the
// LAUV), at the CB, its beam along body +z. It sees the seabed when the beam
// range to the flat seabed, altitude / (cos φ cos θ), is within
// [min_range_m, max_range_m] (so a steep pitch loses the bottom, as on the
// vehicle); it then reports the vertical altitude above the seabed with
// noise, otherwise valid = false and 0.
#pragma once

#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"

namespace lauv::drivers {

struct AltimeterProfile {
  TimingProfile timing;
  double min_range_m = 0.3;
  double max_range_m = 50.0;
  NoiseProfile altitude;  // m
};

class AltimeterDriver final : public SampledSensor {
 public:
  AltimeterDriver(const AltimeterProfile& profile, const SensorSetup& setup);

 private:
  std::int64_t measure(const SensorContext& ctx, OutgoingSample& out) noexcept override;

  AltimeterProfile profile_;
  NoiseChannel altitude_;
};

}  // namespace lauv::drivers
