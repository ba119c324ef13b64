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

class LblDriver final : public SampledSensor {
 public:
  /// `profile.beacons` must not be empty (the profile loader refuses that).
  LblDriver(const LblProfile& profile, const SensorSetup& setup);

 private:
  std::int64_t measure(const SensorContext& ctx, OutgoingSample& out) noexcept override;

  LblProfile profile_;
  std::size_t next_ = 0;  // beacon of the next ping
  NoiseChannel range_;
};

}  // namespace lauv::drivers
