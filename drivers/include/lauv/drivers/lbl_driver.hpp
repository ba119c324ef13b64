// Long-baseline acoustic ranging (the LAUV's acoustic modem interrogating
// transponders). Every ping period the modem pings the next beacon of the
// configured list, in turn. A reply needs the vehicle under water (depth >
// `min_depth_m`: at the surface the transducer is in the air or in the
// surface noise), the beacon within `max_range_m`, and not to be lost
// (`reply_loss`). The reply arrives at ping time + 2 r / c + turnaround: the
// sample's latency is the acoustic travel time, and header.sim_time_ns is
// the arrival. It reports the measured one-way range (true range + noise) and
// the two-way travel time 2 r_measured / c (the modem subtracts the known
// turnaround). Without a reply, valid = false is reported when the listening
// window (2 max_range / c + turnaround) closes. The range is the vehicle's at
// ping time: its motion during the travel time (≤ 2 m/s × 1.4 s) is not modelled.
#pragma once

#include <cstdint>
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
  double reply_loss = 0.0;  // probability that a reply is lost, [0, 1]
  NoiseProfile range;       // m
};

template <class A>
void serialize(A& a, LblBeacon& b) {
  a.field("id", b.id, {.required = true, .doc = "as the modem knows it"});
  a.field("position_ned", b.position_ned,
          {.unit = "m", .required = true, .doc = "from the vehicle's NED origin"});
}

/// "" if every beacon id is given once, else which one is not.
std::string duplicate_beacon_problem(const std::vector<LblBeacon>& beacons, std::size_t i);

template <class A>
void serialize(A& a, LblProfile& p) {
  using model::above;
  a.section("timing", p.timing,
            {.required = true, .doc = "its rate is the ping rate (one beacon per ping, in turn)"});
  a.sections("beacons", p.beacons,
             {.required = true, .min_items = 1, .doc = "the transponders, pinged in turn"});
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
  a.field("reply_loss", p.reply_loss,
          {.range = model::kProbability, .doc = "probability that a reply is lost"});
  a.section("range", p.range, {.doc = "one-way range, m"});
}

class LblDriver final : public SensorOf<lauv_msg_LblRange> {
 public:
  /// `profile.beacons` must not be empty (the profile's validation refuses that).
  LblDriver(const LblProfile& profile, const SensorSetup& setup);

 private:
  std::int64_t measure(const SensorContext& ctx, lauv_msg_LblRange& m) noexcept override;

  LblProfile profile_;
  std::size_t next_ = 0;  // beacon of the next ping
  NoiseChannel range_;
};

}  // namespace lauv::drivers
