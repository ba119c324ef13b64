// A down-looking echo-sounder altimeter (for vehicles that carry one; the
// LAUV's altitude comes from its DVL, and its sounder looks ahead:
// echo_sounder_driver.hpp), at the CB, its beam along body +z. It sees the
// seabed when the range along the beam to the first echo (altitude / (cos φ
// cos θ) over a flat seabed) is within [min_range_m, max_range_m], so a steep
// pitch loses the bottom, as on a vehicle; it then reports the height of the
// echo below it (beam range × cos φ cos θ: the vertical altitude over a flat
// seabed) with noise, otherwise valid = false and 0.
#pragma once

#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/msg/sensors.h"

namespace lauv::drivers {

struct AltimeterProfile {
  TimingProfile timing;
  double min_range_m = 0.3;
  double max_range_m = 50.0;
  NoiseProfile altitude;  // m
};

template <class A>
void serialize(A& a, AltimeterProfile& p) {
  a.section("timing", p.timing, {.required = true});
  a.field("min_range_m", p.min_range_m,
          {.unit = "m", .range = model::at_least(0), .doc = "beam range window"});
  a.field("max_range_m", p.max_range_m, {.unit = "m", .infinity = true, .doc = "> min_range_m"});
  a.rule("max_range_m", [&](const auto&) {
    return range_window_problem(p.min_range_m, p.max_range_m, "min_range_m");
  });
  a.section("altitude", p.altitude, {.doc = "m"});
}

class AltimeterDriver final : public SensorOf<lauv_msg_Altimeter> {
 public:
  AltimeterDriver(const AltimeterProfile& profile, const SensorSetup& setup);

 private:
  std::int64_t measure(const SensorContext& ctx, lauv_msg_Altimeter& m) noexcept override;

  AltimeterProfile profile_;
  NoiseChannel altitude_;
};

}  // namespace lauv::drivers
