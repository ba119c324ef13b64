#include "lauv/drivers/lbl_driver.hpp"

#include <algorithm>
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
  range_.reserve(profile_.beacons.size());
  for (std::size_t i = 0; i < profile_.beacons.size(); ++i)
    range_.emplace_back(profile.range, interval_s(), noise_);
}

std::int64_t LblDriver::measure_message(const SensorContext& ctx, std::size_t i,
                                        lauv_msg_LblRange& m) noexcept {
  const LblBeacon& beacon = profile_.beacons[i];
  const double c = profile_.sound_speed;
  const double r = (beacon.position_ned - ctx.state->position).norm();
  // Every beacon draws the same numbers on every ping, reply or not.
  const bool lost = noise_.uniform() < profile_.reply_loss;
  const bool outlier = noise_.uniform() < profile_.outlier_probability;
  const double extra = noise_.uniform() * profile_.outlier_max_m;
  const double measured =
      std::min(range_[i].apply(r, noise_) + (outlier ? extra : 0.0), profile_.max_range_m);
  const bool reply = ctx.state->position.z() > profile_.min_depth_m && r <= profile_.max_range_m &&
                     !lost && std::isfinite(r);
  if (!reply)
    return kNoMessage;
  // The report leaves the modem when its listening window closes.
  const double window_s = 2.0 * profile_.max_range_m / c + profile_.turnaround_s;
  const std::int64_t report_ns = ctx.sim_time_ns + std::llround(window_s * 1e9);
  fill_header(m.header, ctx.vehicle_name, report_ns);
  m.valid = true;
  m.beacon_id = beacon.id;
  m.range = measured;
  m.travel_time = 2.0 * measured / c;
  return report_ns;
}

}  // namespace lauv::drivers
