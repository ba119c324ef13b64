#include "lauv/drivers/echo_sounder_driver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lauv::drivers {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;
}  // namespace

EchoSounderDriver::EchoSounderDriver(const EchoSounderProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup), profile_(profile) {
  range_ = NoiseChannel(profile.range, interval_s(), noise_);
  const model::Vector3& o = profile.orientation_deg;
  const model::Quaternion beam =
      model::quaternion_from_euler(o.x() * kDegree, o.y() * kDegree, o.z() * kDegree);
  axis_body_ = beam * model::Vector3::UnitX();
  half_angle_ = 0.5 * profile.beam_width_deg * kDegree;
}

double EchoSounderDriver::beam_range(const model::Environment& environment,
                                     const model::Vector3& origin_ned,
                                     const model::Quaternion& q) const noexcept {
  const double r = environment.echo_range_in_cone(origin_ned, q * axis_body_, half_angle_);
  return r >= profile_.min_range_m && r < profile_.max_range_m ? r : profile_.max_range_m;
}

std::int64_t EchoSounderDriver::measure(const SensorContext& ctx,
                                        lauv_msg_EchoSounder& m) noexcept {
  const model::Quaternion& q = ctx.state->attitude;
  const model::Vector3 transducer = ctx.state->position + q * profile_.position_m;
  const double r = beam_range(*ctx.environment, transducer, q);
  // The channel draws on every sample, published or not.
  const double measured = range_.apply(r, noise_);
  if (!(transducer.z() >= profile_.min_depth_m))
    return kNoMessage;
  fill_header(m.header, ctx.vehicle_name, ctx.sim_time_ns);
  m.valid = true;
  // No echo reads the range setting exactly, as the device sends it.
  m.range = r < profile_.max_range_m ? std::clamp(measured, 0.0, profile_.max_range_m)
                                     : profile_.max_range_m;
  return ctx.sim_time_ns;
}

}  // namespace lauv::drivers
