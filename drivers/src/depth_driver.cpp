#include "lauv/drivers/depth_driver.hpp"

#include <algorithm>

namespace lauv::drivers {

DepthDriver::DepthDriver(const DepthProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup), profile_(profile) {
  pressure_ = NoiseChannel(profile.pressure, interval_s(), noise_);
}

std::int64_t DepthDriver::measure(const SensorContext& ctx, lauv_msg_DepthSensor& m) noexcept {
  const double rho = ctx.params->water_density;
  const double g = ctx.params->gravity;
  const double p_atm = profile_.atmospheric_pressure_pa;
  const double depth = ctx.state->position.z();
  const double p = pressure_.apply(p_atm + rho * g * std::max(depth, 0.0), noise_);
  const double rho_driver =
      profile_.driver_water_density > 0.0 ? profile_.driver_water_density : rho;

  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  m.pressure = p;
  m.depth = (p - p_atm) / (rho_driver * g);
  return ctx.sim_time_ns;
}

}  // namespace lauv::drivers
