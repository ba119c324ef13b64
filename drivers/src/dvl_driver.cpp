#include "lauv/drivers/dvl_driver.hpp"

#include <cmath>
#include <numbers>

namespace lauv::drivers {

DvlDriver::DvlDriver(const DvlProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup), profile_(profile) {
  const double dt = interval_s();
  for (auto& c : velocity_)
    c = NoiseChannel(profile.velocity, dt, noise_);
  for (auto& c : beam_)
    c = NoiseChannel(profile.altitude, dt, noise_);
  const double tilt = profile.beam_angle_deg * std::numbers::pi / 180.0;
  cos_beam_ = std::cos(tilt);
  for (int i = 0; i < kDvlBeams; ++i) {
    const double azimuth = (45.0 + 90.0 * i) * std::numbers::pi / 180.0;
    beam_body_[static_cast<std::size_t>(i)] = model::Vector3(
        std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), cos_beam_);
  }
}

std::int64_t DvlDriver::measure(const SensorContext& ctx, lauv_msg_Dvl& m) noexcept {
  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  // Every channel draws on every sample, lock or not.
  double v[3];
  for (int i = 0; i < 3; ++i)
    v[i] = velocity_[static_cast<std::size_t>(i)].apply(ctx.state->nu[i], noise_);
  int returns = 0;
  double vertical_sum = 0.0;
  for (std::size_t i = 0; i < beam_.size(); ++i) {
    const double r =
        ctx.environment->echo_range(ctx.state->position, ctx.state->attitude * beam_body_[i]);
    const double measured = beam_[i].apply(std::isfinite(r) ? r : 0.0, noise_);
    const double vertical = r * cos_beam_;
    const bool ret = std::isfinite(r) && r > 0.0 && vertical >= profile_.min_altitude_m &&
                     vertical <= profile_.max_altitude_m;
    m.beam_range[i] = ret ? measured : 0.0;
    returns += ret ? 1 : 0;
    vertical_sum += ret ? measured * cos_beam_ : 0.0;
  }
  if (returns < 3) {  // the beams that returned are still reported
    m.bottom_lock = false;
    return ctx.sim_time_ns;
  }
  m.bottom_lock = true;
  for (int i = 0; i < 3; ++i)
    m.velocity[i] = v[i];
  m.altitude = vertical_sum / returns;
  return ctx.sim_time_ns;
}

void DvlDriver::without_lock(lauv_msg_Dvl& m) noexcept {
  const lauv_msg_Header header = m.header;
  m = lauv_msg_Dvl{};
  m.header = header;
  m.bottom_lock = false;
}

}  // namespace lauv::drivers
