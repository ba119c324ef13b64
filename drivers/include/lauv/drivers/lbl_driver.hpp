// Long-baseline acoustic ranging, as the LAUV's acoustic modem does it (a
// WHOI Micro-Modem with LSTS DUNE's Sensors.MLBL driver). Every ping period
// the modem interrogates all the configured transponders at once and listens
// for `2 max_range_m / c + turnaround_s`; when that window closes it reports
// the travel times of the replies it heard in one line, and the driver
// stamps every range with the report's time (header.sim_time_ns: the report,
// not the reply). A reply needs the vehicle under water (depth >
// `min_depth_m`: at the surface the transducer is in the air or in the
// surface noise), the beacon within `max_range_m`, and not to be lost
// (`reply_loss`); a transponder that did not reply gets no message, as on the
// vehicle. With probability `outlier_probability` a reply is an outlier
// (multipath, a false detection): its range is longer by up to
// `outlier_max_m` (uniform; at most max_range_m). A message reports the
// measured one-way range (true range + noise, a channel per beacon) and the
// two-way travel time 2 r_measured / c (the modem subtracts the known
// turnaround). The range is the vehicle's at ping time: its motion during the
// travel time (≤ 2 m/s × 2 s) is not modelled.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/msg/sensors.h"

namespace lauv::drivers {

struct LblBeacon {
  std::uint32_t id = 0;
  model::Vector3 position_ned = model::Vector3::Zero();  // m
};

struct LblProfile {
  TimingProfile timing;  // its rate is the ping rate (1 / ping period)
  std::vector<LblBeacon> beacons;
  double sound_speed = 1500.0;  // m/s
  double turnaround_s = 0.0;    // transponder's reply delay
  double min_depth_m = 0.5;
  double max_range_m = 1000.0;
  double reply_loss = 0.0;           // probability that a reply is lost, [0, 1]
  double outlier_probability = 0.0;  // probability that a reply is an outlier, [0, 1]
  double outlier_max_m = 0.0;        // an outlier is longer by up to this, m
  NoiseProfile range;                // m
};

template <class A>
void serialize(A& a, LblBeacon& b) {
  a.field("id", b.id, {.required = true, .doc = "as the modem knows it"});
  a.field("position_ned", b.position_ned,
          {.unit = "m", .required = true, .doc = "from the vehicle's NED origin"});
}

/// When the modem reports: 2 max_range / c + turnaround after the ping, s.
double listening_window_s(const LblProfile& p) noexcept;
/// "" if the listening window closes before the next ping, else why.
std::string listening_window_problem(const LblProfile& p);

/// "" if every beacon id is given once, else which one is not.
std::string duplicate_beacon_problem(const std::vector<LblBeacon>& beacons, std::size_t i);

template <class A>
void serialize(A& a, LblProfile& p) {
  using model::above;
  a.section("timing", p.timing,
            {.required = true, .doc = "its rate is the ping rate (all beacons per ping)"});
  a.sections("beacons", p.beacons,
             {.required = true, .min_items = 1, .doc = "the transponders, all pinged at once"});
  for (std::size_t i = 0; i < p.beacons.size(); ++i) {
    const std::string key = "beacons[" + std::to_string(i) + "].id";
    a.rule(key.c_str(), [&p, i](const auto&) { return duplicate_beacon_problem(p.beacons, i); });
  }
  a.field("sound_speed", p.sound_speed, {.unit = "m/s", .range = above(0)});
  a.field("turnaround_s", p.turnaround_s,
          {.unit = "s", .range = model::at_least(0), .doc = "transponder reply delay"});
  a.field("min_depth_m", p.min_depth_m,
          {.unit = "m", .doc = "no reply with the vehicle shallower (transducer in the air)"});
  a.field("max_range_m", p.max_range_m,
          {.unit = "m", .range = above(0), .doc = "no reply from farther"});
  a.rule("max_range_m", [&](const auto&) { return listening_window_problem(p); });
  a.field("reply_loss", p.reply_loss,
          {.range = model::kProbability, .doc = "probability that a reply is lost"});
  a.field("outlier_probability", p.outlier_probability,
          {.range = model::kProbability, .doc = "probability that a reply is an outlier"});
  a.field("outlier_max_m", p.outlier_max_m,
          {.unit = "m", .range = model::at_least(0), .doc = "an outlier is longer by up to this"});
  a.section("range", p.range, {.doc = "one-way range, m"});
}

class LblDriver final : public SensorOf<lauv_msg_LblRange> {
 public:
  /// `profile.beacons` must not be empty (the profile's validation refuses that).
  LblDriver(const LblProfile& profile, const SensorSetup& setup);

 private:
  std::size_t messages_per_sample() const noexcept override { return profile_.beacons.size(); }
  std::int64_t measure_message(const SensorContext& ctx, std::size_t beacon,
                               lauv_msg_LblRange& m) noexcept override;

  LblProfile profile_;
  std::vector<NoiseChannel> range_;  // one per beacon (its own turn-on bias)
  std::int64_t window_ns_;           // listening_window_s, ns
};

}  // namespace lauv::drivers
