#include "lauv/drivers/gps_driver.hpp"

#include <algorithm>
#include <cmath>

#include "angles.hpp"

namespace lauv::drivers {

GpsDriver::GpsDriver(const GpsProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup),
      profile_(profile),
      plane_(setup.origin),
      ttff_ns_(std::llround(profile.time_to_first_fix_s * 1e9)) {
  const double dt = interval_s();
  north_ = NoiseChannel(profile.horizontal, dt, noise_);
  east_ = NoiseChannel(profile.horizontal, dt, noise_);
  down_ = NoiseChannel(profile.vertical, dt, noise_);
  speed_ = NoiseChannel(profile.speed, dt, noise_);
  course_ = NoiseChannel(profile.course, dt, noise_);
  horizontal_accuracy_m_ = profile.horizontal_accuracy_m > 0.0
                               ? profile.horizontal_accuracy_m
                               : std::sqrt(2.0 * error_variance(profile.horizontal));
  vertical_accuracy_m_ = profile.vertical_accuracy_m > 0.0
                             ? profile.vertical_accuracy_m
                             : std::sqrt(error_variance(profile.vertical));
}

model::Vector3 GpsDriver::antenna_ned(const SensorContext& ctx) const noexcept {
  return ctx.state->position +
         ctx.state->attitude * model::Vector3(0.0, 0.0, -profile_.antenna_height_m);
}

void GpsDriver::observe(const SensorContext& ctx) noexcept {
  const bool in_air = antenna_ned(ctx).z() <= profile_.max_antenna_depth_m;
  if (!in_air)
    surfaced_since_ns_ = -1;
  else if (surfaced_since_ns_ < 0)
    surfaced_since_ns_ = ctx.sim_time_ns;
}

void GpsDriver::without_fix(lauv_msg_Gps& m) noexcept {
  const lauv_msg_Header header = m.header;
  m = lauv_msg_Gps{};
  m.header = header;
  m.valid = false;
  m.satellites = 0;
  m.hdop = 99.99;
  m.vdop = 99.99;
  m.horizontal_accuracy = kNoFixAccuracy;
  m.vertical_accuracy = kNoFixAccuracy;
}

std::int64_t GpsDriver::measure(const SensorContext& ctx, lauv_msg_Gps& m) noexcept {
  const model::Vector3 antenna = antenna_ned(ctx);
  const model::Vector3 v_ned = ctx.state->attitude * model::Vector3(ctx.state->nu.head<3>());
  // Every channel draws on every sample, fix or not, so the stream does not
  // depend on the vehicle's path.
  const model::Vector3 error(north_.apply(0.0, noise_), east_.apply(0.0, noise_),
                             down_.apply(0.0, noise_));
  const double sog = speed_.apply(std::hypot(v_ned.x(), v_ned.y()), noise_);
  const double cog = course_.apply(std::atan2(v_ned.y(), v_ned.x()), noise_);

  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  const bool fix = surfaced_since_ns_ >= 0 && ctx.sim_time_ns - surfaced_since_ns_ >= ttff_ns_;
  if (!fix) {
    without_fix(m);
    return ctx.sim_time_ns;
  }
  m.valid = true;
  const GeodeticPosition p = plane_.ned_to_geodetic(antenna + error);
  m.satellites = profile_.satellites;
  m.hdop = profile_.hdop;
  m.vdop = profile_.vdop;
  m.horizontal_accuracy = horizontal_accuracy_m_;
  m.vertical_accuracy = vertical_accuracy_m_;
  m.latitude = p.latitude_deg;
  m.longitude = p.longitude_deg;
  m.altitude = p.altitude_m;
  m.speed_over_ground = std::max(sog, 0.0);
  m.course_over_ground = wrap_two_pi(cog);
  return ctx.sim_time_ns;
}

}  // namespace lauv::drivers
