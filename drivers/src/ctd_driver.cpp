#include "lauv/drivers/ctd_driver.hpp"

#include <algorithm>

#include "lauv/model/seawater.hpp"

namespace lauv::drivers {

CtdDriver::CtdDriver(const CtdProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup), profile_(profile) {
  const double dt = interval_s();
  conductivity_ = NoiseChannel(profile.conductivity, dt, noise_);
  temperature_ = NoiseChannel(profile.temperature, dt, noise_);
  pressure_ = NoiseChannel(profile.pressure, dt, noise_);
}

std::int64_t CtdDriver::measure(const SensorContext& ctx, lauv_msg_Ctd& m) noexcept {
  namespace sw = model::seawater;
  const double rho = ctx.params->water_density;
  const double g = ctx.params->gravity;
  const double p_atm = profile_.atmospheric_pressure_pa;
  const double depth = std::max(ctx.state->position.z(), 0.0);
  const bool in_water = ctx.state->position.z() > 0.0;
  const model::WaterPoint water = ctx.environment->water_at(depth);
  const double sea_dbar = rho * g * depth * 1e-4;  // 1 dbar = 10⁴ Pa
  const double c_true =
      in_water ? sw::conductivity(water.salinity, water.temperature, sea_dbar) : 0.0;
  // Every channel draws on every sample, in or out of the water.
  const double c = conductivity_.apply(c_true, noise_);
  const double t = temperature_.apply(water.temperature, noise_);
  const double p = pressure_.apply(p_atm + rho * g * depth, noise_);
  const double p_dbar = std::max(p - p_atm, 0.0) * 1e-4;
  const double s = sw::salinity(std::max(c, 0.0), t, p_dbar);

  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  m.conductivity = c;
  m.temperature = t;
  m.pressure = p;
  m.salinity = s;
  m.sound_speed = sw::sound_speed(t, s, p_dbar * 1e4 / (rho * g));
  return ctx.sim_time_ns;
}

}  // namespace lauv::drivers
