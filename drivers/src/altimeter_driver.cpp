#include "lauv/drivers/altimeter_driver.hpp"

#include <cmath>

namespace lauv::drivers {

AltimeterDriver::AltimeterDriver(const AltimeterProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup), profile_(profile) {
  altitude_ = NoiseChannel(profile.altitude, interval_s(), noise_);
}

std::int64_t AltimeterDriver::measure(const SensorContext& ctx, lauv_msg_Altimeter& m) noexcept {
  // The range along the beam (body +z) to the first echo, seabed or
  // obstacle (altitude / (cos φ cos θ) over a flat seabed), and the height
  // of that echo below the sounder: the vertical altitude over a flat seabed.
  const model::Vector3 beam_ned = ctx.state->attitude * model::Vector3::UnitZ();
  const double beam = ctx.environment->echo_range(ctx.state->position, beam_ned);
  const double altitude = beam * beam_ned.z();
  const bool valid = std::isfinite(beam) && beam_ned.z() > 0.0 && beam > 0.0 &&
                     beam >= profile_.min_range_m && beam <= profile_.max_range_m;
  const double h = altitude_.apply(valid ? altitude : 0.0, noise_);

  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  m.valid = valid;
  m.altitude = valid ? h : 0.0;
  return ctx.sim_time_ns;
}

}  // namespace lauv::drivers
