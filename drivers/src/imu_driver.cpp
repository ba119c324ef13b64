#include "lauv/drivers/imu_driver.hpp"

#include "angles.hpp"

namespace lauv::drivers {

ImuDriver::ImuDriver(const ImuProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup) {
  const double dt = interval_s();
  for (auto& c : gyro_)
    c = NoiseChannel(profile.gyro, dt, noise_);
  for (auto& c : accel_)
    c = NoiseChannel(profile.accelerometer, dt, noise_);
  roll_ = NoiseChannel(profile.roll_pitch, dt, noise_);
  pitch_ = NoiseChannel(profile.roll_pitch, dt, noise_);
  yaw_ = NoiseChannel(profile.yaw, dt, noise_);
  heading_ = NoiseChannel(profile.heading, dt, noise_);
}

std::int64_t ImuDriver::measure(const SensorContext& ctx, lauv_msg_Imu& m) noexcept {
  const model::VehicleState& s = *ctx.state;
  const model::Vector3 v = s.nu.head<3>();
  const model::Vector3 w = s.nu.tail<3>();
  // Before the first step there is no ν̇ yet: take it as zero.
  const model::Vector3 v_dot =
      ctx.acceleration ? model::Vector3(ctx.acceleration->head<3>()) : model::Vector3::Zero();
  const model::Vector3 a = v_dot + w.cross(v);
  const model::Vector3 g_body =
      s.attitude.toRotationMatrix().transpose() * model::Vector3(0.0, 0.0, ctx.params->gravity);
  const model::Vector3 f = a - g_body;
  const model::Vector3 euler = model::euler_from_quaternion(s.attitude);

  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  for (int i = 0; i < 3; ++i) {
    m.angular_velocity[i] = gyro_[static_cast<std::size_t>(i)].apply(w[i], noise_);
    m.specific_force[i] = accel_[static_cast<std::size_t>(i)].apply(f[i], noise_);
  }
  m.attitude[0] = wrap_pi(roll_.apply(euler[0], noise_));
  m.attitude[1] = wrap_pi(pitch_.apply(euler[1], noise_));
  // The heading is the AHRS's yaw (LSTS DUNE's GX3 driver sets psi_magnetic
  // = psi), plus the heading channel's error of its own, if any.
  const double yaw = yaw_.apply(euler[2], noise_);
  m.attitude[2] = wrap_pi(yaw);
  m.heading = wrap_two_pi(heading_.apply(yaw, noise_));
  return ctx.sim_time_ns;
}

}  // namespace lauv::drivers
