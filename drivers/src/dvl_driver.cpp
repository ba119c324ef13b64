#include "lauv/drivers/dvl_driver.hpp"

#include <cmath>

namespace lauv::drivers {

DvlDriver::DvlDriver(const DvlProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup), profile_(profile) {
  const double dt = interval_s();
  for (auto& c : velocity_)
    c = NoiseChannel(profile.velocity, dt, noise_);
  altitude_ = NoiseChannel(profile.altitude, dt, noise_);
}

std::int64_t DvlDriver::measure(const SensorContext& ctx, lauv_msg_Dvl& m) noexcept {
  const double altitude = ctx.environment->altitude(ctx.state->position.z());
  const bool lock = std::isfinite(altitude) && altitude >= profile_.min_altitude_m &&
                    altitude <= profile_.max_altitude_m;
  double v[3];
  for (int i = 0; i < 3; ++i)
    v[i] = velocity_[static_cast<std::size_t>(i)].apply(ctx.state->nu[i], noise_);
  const double h = altitude_.apply(lock ? altitude : 0.0, noise_);

  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  if (!lock) {
    without_lock(m);
    return ctx.sim_time_ns;
  }
  m.bottom_lock = true;
  for (int i = 0; i < 3; ++i)
    m.velocity[i] = v[i];
  m.altitude = h;
  return ctx.sim_time_ns;
}

void DvlDriver::without_lock(lauv_msg_Dvl& m) noexcept {
  const lauv_msg_Header header = m.header;
  m = lauv_msg_Dvl{};
  m.header = header;
  m.bottom_lock = false;
}

}  // namespace lauv::drivers
