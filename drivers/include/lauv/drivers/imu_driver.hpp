// The IMU/AHRS (a MicroStrain 3DM-GX-class unit on the LAUV), mounted at the
// CB with its axes along the body axes (lever arm not modelled):
//   angular velocity  ω = (p, q, r) + gyro noise
//   specific force    f = a − g, a = v̇ + ω × v (the CB's inertial
//                     acceleration in body axes, from the step's ν̇ and ν),
//                     g = R(q)ᵀ (0, 0, g): level and at rest it reads (0, 0, −g)
//   attitude          ZYX roll, pitch, yaw of the truth + the AHRS filter's error
//   heading           the measured yaw wrapped to [0, 2π), + an error of its own
//                     (the heading channel; 0 for an AHRS whose heading is its yaw)
#pragma once

#include <array>

#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/msg/sensors.h"

namespace lauv::drivers {

struct ImuProfile {
  TimingProfile timing;
  NoiseProfile gyro;           // per axis, rad/s
  NoiseProfile accelerometer;  // per axis, m/s²
  NoiseProfile roll_pitch;     // AHRS roll and pitch, rad
  NoiseProfile yaw;            // AHRS yaw, rad
  NoiseProfile heading;        // heading's error on top of the yaw's, rad
};

template <class A>
void serialize(A& a, ImuProfile& p) {
  a.section("timing", p.timing, {.required = true});
  a.section("gyro", p.gyro, {.doc = "per axis, rad/s"});
  a.section("accelerometer", p.accelerometer, {.doc = "per axis, m/s²"});
  a.section("roll_pitch", p.roll_pitch, {.doc = "AHRS roll and pitch, rad"});
  a.section("yaw", p.yaw, {.doc = "AHRS yaw, rad"});
  a.section("heading", p.heading, {.doc = "heading's own error on top of the yaw's, rad"});
}

class ImuDriver final : public SensorOf<lauv_msg_Imu> {
 public:
  ImuDriver(const ImuProfile& profile, const SensorSetup& setup);

 private:
  std::int64_t measure(const SensorContext& ctx, lauv_msg_Imu& m) noexcept override;

  std::array<NoiseChannel, 3> gyro_;
  std::array<NoiseChannel, 3> accel_;
  NoiseChannel roll_, pitch_, yaw_, heading_;
};

}  // namespace lauv::drivers
