// The forward-looking echo sounder (an Imagenex 852 on the LAUV; LSTS DUNE
// Sensors.Imagenex852). Its transducer sits `position_m` from the CB (body
// axes) and its beam points along the beam frame's x, the body's x turned by
// `orientation_deg` (roll, pitch, yaw, ZYX as DUNE's "Sonar orientation":
// 0, 0, 0 looks ahead, pitch −90 looks down). The beam is a cone of
// `beam_width_deg`, and the nearest echo of any ray in it (seabed or
// obstacle, exactly: model::Environment::echo_range_in_cone) is the reading.
//
// As the device and its driver do: an echo nearer than min_range_m or none
// within the range setting max_range_m reads max_range_m, valid (the 852
// reports its range setting when nothing returns); with the transducer
// shallower than min_depth_m nothing is published (DUNE's driver does not use
// the device at the surface).
#pragma once

#include <array>

#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/msg/sensors.h"

namespace lauv::drivers {

struct EchoSounderProfile {
  TimingProfile timing;
  model::Vector3 position_m = model::Vector3::Zero();       // transducer from the CB, body axes
  model::Vector3 orientation_deg = model::Vector3::Zero();  // beam: roll, pitch, yaw from body x
  double beam_width_deg = 10.0;                             // full cone angle
  double min_range_m = 0.15;
  double max_range_m = 30.0;  // the range setting
  double min_depth_m = 0.2;   // not published with the transducer shallower
  NoiseProfile range;         // m
};

template <class A>
void serialize(A& a, EchoSounderProfile& p) {
  a.section("timing", p.timing, {.required = true});
  a.field("position_m", p.position_m, {.unit = "m", .doc = "transducer from the CB, body axes"});
  a.field("orientation_deg", p.orientation_deg,
          {.unit = "deg",
           .doc = "beam roll, pitch, yaw from body x (0, 0, 0: ahead; pitch −90: down)"});
  a.field("beam_width_deg", p.beam_width_deg,
          {.unit = "deg", .range = model::between(0, 90), .doc = "full cone angle"});
  a.field("min_range_m", p.min_range_m,
          {.unit = "m", .range = model::at_least(0), .doc = "a nearer echo is no echo"});
  a.field("max_range_m", p.max_range_m,
          {.unit = "m",
           .range = model::above(0),
           .doc = "the range setting: read when nothing returns"});
  a.rule("max_range_m", [&](const auto&) {
    return range_window_problem(p.min_range_m, p.max_range_m, "min_range_m");
  });
  a.field("min_depth_m", p.min_depth_m,
          {.unit = "m", .doc = "nothing is published with the transducer shallower"});
  a.section("range", p.range, {.doc = "m"});
}

class EchoSounderDriver final : public SensorOf<lauv_msg_EchoSounder> {
 public:
  EchoSounderDriver(const EchoSounderProfile& profile, const SensorSetup& setup);

  /// The range the beam reads from `origin_ned` with the body attitude `q`:
  /// the nearest echo in its cone, or max_range_m (no noise).
  double beam_range(const model::Environment& environment, const model::Vector3& origin_ned,
                    const model::Quaternion& q) const noexcept;

 private:
  std::int64_t measure(const SensorContext& ctx, lauv_msg_EchoSounder& m) noexcept override;

  EchoSounderProfile profile_;
  model::Vector3 axis_body_;  // unit
  double half_angle_;         // rad
  NoiseChannel range_;
};

}  // namespace lauv::drivers
