#include "lauv/drivers/lbl_driver.hpp"

#include <cmath>
#include <stdexcept>

namespace lauv::drivers {

std::string duplicate_beacon_problem(const std::vector<LblBeacon>& beacons, std::size_t i) {
  for (std::size_t j = 0; j < i && i < beacons.size(); ++j) {
    if (beacons[j].id == beacons[i].id)
      return "beacon id " + std::to_string(beacons[i].id) + " is given twice";
  }
  return "";
}

LblDriver::LblDriver(const LblProfile& profile, const SensorSetup& setup)
    : SensorOf(profile.timing, setup), profile_(profile) {
  if (profile_.beacons.empty())
    throw std::invalid_argument("LblDriver: no beacons");
  range_ = NoiseChannel(profile.range, interval_s() * static_cast<double>(profile_.beacons.size()),
                        noise_);
}

std::int64_t LblDriver::measure(const SensorContext& ctx, lauv_msg_LblRange& m) noexcept {
  const LblBeacon& beacon = profile_.beacons[next_];
  next_ = (next_ + 1) % profile_.beacons.size();
  const double c = profile_.sound_speed;
  const double r = (beacon.position_ned - ctx.state->position).norm();
  const bool lost = noise_.uniform() < profile_.reply_loss;
  const double measured = range_.apply(r, noise_);
  const bool reply = ctx.state->position.z() > profile_.min_depth_m && r <= profile_.max_range_m &&
                     !lost && std::isfinite(r);

  const double wait_s =
      (reply ? 2.0 * r / c : 2.0 * profile_.max_range_m / c) + profile_.turnaround_s;
  const std::int64_t arrival_ns = ctx.sim_time_ns + std::llround(wait_s * 1e9);

  fill_header(m.header, ctx.vehicle_name, arrival_ns);
  m.valid = reply;
  m.beacon_id = beacon.id;
  m.range = reply ? measured : 0.0;
  m.travel_time = reply ? 2.0 * measured / c : 0.0;
  return arrival_ns;
}

}  // namespace lauv::drivers
