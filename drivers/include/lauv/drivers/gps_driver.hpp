// The GPS receiver (a u-blox-class receiver on the LAUV). Its antenna sits
// `antenna_height_m` above the CB on the body's −z axis. A fix needs the
// antenna within `max_antenna_depth_m` of the surface, continuously for
// `time_to_first_fix_s` (counted from the first tick at which it surfaced,
// the start of the run included): water blocks GPS, and a receiver that lost
// its satellites needs time to reacquire. Without a fix the sample has
// valid = false, satellites 0, DOPs 99.99, accuracies kNoFixAccuracy and zero
// position and velocity.
//
// With a fix: WGS-84 latitude, longitude and ellipsoidal height of the
// antenna's NED position plus the position error (north and east from the
// horizontal profile, down from the vertical one, metres), converted exactly
// (geodetic.hpp); speed over ground and course over ground (rad in [0, 2π))
// of the NED velocity, each with its own noise; the satellites, DOPs and the
// receiver's own accuracy estimates (u-blox PUBX,00 hAcc and vAcc, which
// LSTS DUNE's GPS driver reads and a navigation filter gates on).
#pragma once

#include <cstdint>

#include "lauv/drivers/geodetic.hpp"
#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/msg/sensors.h"

namespace lauv::drivers {

struct GpsProfile {
  TimingProfile timing;
  double antenna_height_m = 0.1;     // above the CB, along body −z
  double max_antenna_depth_m = 0.5;  // antenna depth at or above which it sees the sky
  double time_to_first_fix_s = 5.0;  // after surfacing
  std::uint32_t satellites = 9;      // reported with a fix
  double hdop = 0.9;                 // reported with a fix
  double vdop = 1.3;                 // reported with a fix
  /// The receiver's accuracy estimates reported with a fix, m; 0: the
  /// profile's own 1σ (√(2 σ²) of the horizontal errors, σ of the vertical).
  double horizontal_accuracy_m = 0.0;
  double vertical_accuracy_m = 0.0;
  NoiseProfile horizontal;  // north and east error, m
  NoiseProfile vertical;    // down error, m
  NoiseProfile speed;       // speed over ground, m/s
  NoiseProfile course;      // course over ground, rad
};

template <class A>
void serialize(A& a, GpsProfile& p) {
  using model::at_least;
  a.section("timing", p.timing, {.required = true});
  a.field("antenna_height_m", p.antenna_height_m, {.unit = "m", .doc = "above the CB, body −z"});
  a.field("max_antenna_depth_m", p.max_antenna_depth_m,
          {.unit = "m",
           .range = at_least(0),
           .doc = "a fix only with the antenna within this depth of the surface"});
  a.field("time_to_first_fix_s", p.time_to_first_fix_s,
          {.unit = "s", .range = at_least(0), .doc = "after each surfacing (and at start)"});
  a.field("satellites", p.satellites, {.range = model::between(1, 255), .doc = "with a fix"});
  a.field("hdop", p.hdop, {.range = model::above(0), .doc = "with a fix"});
  a.field("vdop", p.vdop, {.range = model::above(0), .doc = "with a fix"});
  a.field("horizontal_accuracy_m", p.horizontal_accuracy_m,
          {.unit = "m",
           .range = at_least(0),
           .doc = "reported with a fix (hAcc); 0: the horizontal errors' 1σ, √2 σ"});
  a.field("vertical_accuracy_m", p.vertical_accuracy_m,
          {.unit = "m",
           .range = at_least(0),
           .doc = "reported with a fix (vAcc); 0: the vertical error's σ"});
  a.section("horizontal", p.horizontal, {.doc = "north and east error, m"});
  a.section("vertical", p.vertical, {.doc = "down error, m"});
  a.section("speed", p.speed, {.doc = "speed over ground, m/s"});
  a.section("course", p.course, {.doc = "course over ground, rad"});
}

class GpsDriver final : public SensorOf<lauv_msg_Gps> {
 public:
  /// The fix is converted to WGS-84 through `setup.origin`.
  GpsDriver(const GpsProfile& profile, const SensorSetup& setup);

  /// What the receiver reports without a fix (header kept): not valid, no
  /// satellites, DOPs 99.99, accuracies kNoFixAccuracy, no position or velocity.
  static void without_fix(lauv_msg_Gps& m) noexcept;
  /// The accuracy estimate without a fix, m: large, so that a filter gating
  /// on it alone rejects the sample too.
  static constexpr double kNoFixAccuracy = 1e4;

 private:
  void observe(const SensorContext& ctx) noexcept override;
  std::int64_t measure(const SensorContext& ctx, lauv_msg_Gps& m) noexcept override;
  model::Vector3 antenna_ned(const SensorContext& ctx) const noexcept;

  GpsProfile profile_;
  LocalTangentPlane plane_;
  std::int64_t ttff_ns_;
  std::int64_t surfaced_since_ns_ = -1;  // −1: antenna under water
  NoiseChannel north_, east_, down_, speed_, course_;
  double horizontal_accuracy_m_, vertical_accuracy_m_;
};

}  // namespace lauv::drivers
