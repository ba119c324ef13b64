#include "lauv/drivers/depth_driver.hpp"

#include <algorithm>

namespace lauv::drivers {

DepthDriver::DepthDriver(const DepthProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup), profile_(profile) {
  pressure_ = NoiseChannel(profile.pressure, interval_s(), noise_);
  zero_pa_ = profile.atmospheric_pressure_pa;
}

std::int64_t DepthDriver::measure(const SensorContext& ctx, lauv_msg_DepthSensor& m) noexcept {
  const double rho = ctx.params->water_density;
  const double g = ctx.params->gravity;
  const double p_atm = profile_.atmospheric_pressure_pa;
  const double depth = ctx.state->position.z();
  const double p = pressure_.apply(p_atm + rho * g * std::max(depth, 0.0), noise_);
  const double rho_driver =
      profile_.driver_water_density > 0.0 ? profile_.driver_water_density : rho;
  const double g_driver = profile_.driver_gravity > 0.0 ? profile_.driver_gravity : g;
  if (!zeroed_ && profile_.zero_at_surface_m > 0.0 && depth <= profile_.zero_at_surface_m) {
    zeroed_ = true;
    zero_pa_ = p;
  }

  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  m.pressure = p;
  m.depth = (p - zero_pa_) / (rho_driver * g_driver);
  return ctx.sim_time_ns;
}

}  // namespace lauv::drivers
