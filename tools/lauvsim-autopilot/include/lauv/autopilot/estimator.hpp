// The autopilot's state estimate, from the simulated sensors only (never the
// ground truth): depth from the pressure sensor, attitude and rates from the
// IMU/AHRS, heading from the compass, speed from the DVL while it has bottom
// lock and otherwise from the measured propeller rpm (the steady-state
// thrust/drag balance of PlantModel). The samples are plain structs so that
// the estimator knows nothing of DDS: the process fills them from the
// messages, the tests from a model::World.
//
// Everything depends only on the samples' contents and stamps (sim time),
// never on when they arrived: the same samples give the same estimate.
#pragma once

#include <array>
#include <cstdint>

#include "lauv/autopilot/plant_model.hpp"

namespace lauv::autopilot {

struct ImuSample {
  std::int64_t sim_time_ns = 0;
  std::array<double, 3> angular_velocity{};  // rad/s, p q r
  std::array<double, 3> attitude{};          // rad, roll pitch yaw
  double heading = 0.0;                      // rad in [0, 2π)
};

struct DepthSample {
  std::int64_t sim_time_ns = 0;
  double depth = 0.0;  // m, positive down
};

struct DvlSample {
  std::int64_t sim_time_ns = 0;
  bool bottom_lock = false;
  std::array<double, 3> velocity{};  // m/s over ground, body frame
};

struct ThrusterSample {
  std::int64_t sim_time_ns = 0;
  double rpm = 0.0;
};

enum class SpeedSource { kNone, kDvl, kRpm };

struct Estimate {
  double depth = 0.0;       // m
  double depth_rate = 0.0;  // m/s, filtered difference of the depth samples
  double roll = 0.0, pitch = 0.0;
  double heading = 0.0;  // rad in [0, 2π)
  double p = 0.0, q = 0.0, r = 0.0;
  double speed = 0.0;  // m/s, surge
  SpeedSource speed_source = SpeedSource::kNone;
  std::int64_t sim_time_ns = 0;  // newest sample stamp
};

class Estimator {
 public:
  /// `depth_rate_tau`: time constant (s) of the depth-rate filter; a DVL sample
  /// older than `dvl_timeout` (s) of sim time no longer counts as lock.
  explicit Estimator(const PlantModel& plant, double depth_rate_tau = 0.3,
                     double dvl_timeout = 1.0);

  // Non-finite values in a sample make it ignored (counted in rejected()).
  void add(const ImuSample& s);
  void add(const DepthSample& s);
  void add(const DvlSample& s);
  void add(const ThrusterSample& s);

  /// An IMU and a depth sample have arrived: enough to steer.
  bool ready() const { return have_imu_ && have_depth_; }
  Estimate estimate() const;
  std::uint64_t rejected() const { return rejected_; }

 private:
  PlantModel plant_;
  double tau_;
  std::int64_t dvl_timeout_ns_;
  Estimate e_;
  bool have_imu_ = false, have_depth_ = false, have_rpm_ = false;
  DvlSample dvl_{};
  bool have_dvl_ = false;
  double rpm_ = 0.0;
  DepthSample last_depth_{};
  std::uint64_t rejected_ = 0;
};

/// x wrapped into (−π, π].
double wrap_pi(double x);

}  // namespace lauv::autopilot
