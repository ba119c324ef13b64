#include "lauv/drivers/lbl_driver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lauv::drivers {

double listening_window_s(const LblProfile& p) noexcept {
  return 2.0 * p.max_range_m / p.sound_speed + p.turnaround_s;
}

std::string listening_window_problem(const LblProfile& p) {
  const double window = listening_window_s(p);
  const double period = 1.0 / p.timing.rate_hz;
  if (window < period)
    return "";
  std::ostringstream s;
  s << "the listening window 2 max_range_m / sound_speed + turnaround_s = " << window
    << " s must be shorter than the ping period, " << period << " s";
  return s.str();
}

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
  window_ns_ = std::llround(listening_window_s(profile_) * 1e9);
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
      std::clamp(range_[i].apply(r, noise_) + (outlier ? extra : 0.0), 0.0, profile_.max_range_m);
  const bool reply = ctx.state->position.z() > profile_.min_depth_m && r <= profile_.max_range_m &&
                     !lost && std::isfinite(r);
  if (!reply)
    return kNoMessage;
  // The report leaves the modem when its listening window closes.
  const std::int64_t report_ns = ctx.sim_time_ns + window_ns_;
  fill_header(m.header, ctx.vehicle_name, report_ns);
  m.valid = true;
  m.beacon_id = beacon.id;
  m.range = measured;
  m.travel_time = 2.0 * measured / c;
  return report_ns;
}

}  // namespace lauv::drivers
