#include "lauv/autopilot/estimator.hpp"

#include <algorithm>
#include <cmath>

namespace lauv::autopilot {
namespace {

bool finite(const std::array<double, 3>& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

}  // namespace

double wrap_pi(double x) {
  if (!std::isfinite(x))
    return x;
  double y = std::remainder(x, 2.0 * M_PI);  // [−π, π]
  if (y <= -M_PI)
    y += 2.0 * M_PI;
  return y;
}

Estimator::Estimator(const PlantModel& plant, double depth_rate_tau, double dvl_timeout)
    : plant_(plant),
      tau_(depth_rate_tau),
      dvl_timeout_ns_(static_cast<std::int64_t>(std::llround(dvl_timeout * 1e9))) {}

void Estimator::add(const ImuSample& s) {
  if (!finite(s.angular_velocity) || !finite(s.attitude) || !std::isfinite(s.heading)) {
    ++rejected_;
    return;
  }
  e_.p = s.angular_velocity[0];
  e_.q = s.angular_velocity[1];
  e_.r = s.angular_velocity[2];
  e_.roll = s.attitude[0];
  e_.pitch = s.attitude[1];
  e_.heading = std::fmod(std::fmod(s.heading, 2.0 * M_PI) + 2.0 * M_PI, 2.0 * M_PI);
  e_.sim_time_ns = std::max(e_.sim_time_ns, s.sim_time_ns);
  have_imu_ = true;
}

void Estimator::add(const DepthSample& s) {
  if (!std::isfinite(s.depth)) {
    ++rejected_;
    return;
  }
  if (have_depth_ && s.sim_time_ns > last_depth_.sim_time_ns) {
    const double dt = static_cast<double>(s.sim_time_ns - last_depth_.sim_time_ns) / 1e9;
    const double raw = (s.depth - last_depth_.depth) / dt;
    const double a = tau_ > 0.0 ? dt / (tau_ + dt) : 1.0;  // first-order low-pass
    e_.depth_rate += a * (raw - e_.depth_rate);
  }
  if (!have_depth_ || s.sim_time_ns >= last_depth_.sim_time_ns) {
    last_depth_ = s;
    e_.depth = s.depth;
  }
  e_.sim_time_ns = std::max(e_.sim_time_ns, s.sim_time_ns);
  have_depth_ = true;
}

void Estimator::add(const DvlSample& s) {
  if (s.bottom_lock && !finite(s.velocity)) {
    ++rejected_;
    return;
  }
  dvl_ = s;
  have_dvl_ = true;
  e_.sim_time_ns = std::max(e_.sim_time_ns, s.sim_time_ns);
}

void Estimator::add(const ThrusterSample& s) {
  if (!std::isfinite(s.rpm)) {
    ++rejected_;
    return;
  }
  rpm_ = s.rpm;
  have_rpm_ = true;
  e_.sim_time_ns = std::max(e_.sim_time_ns, s.sim_time_ns);
}

Estimate Estimator::estimate() const {
  Estimate e = e_;
  const bool dvl_fresh =
      have_dvl_ && dvl_.bottom_lock && e.sim_time_ns - dvl_.sim_time_ns <= dvl_timeout_ns_;
  if (dvl_fresh) {
    e.speed = dvl_.velocity[0];
    e.speed_source = SpeedSource::kDvl;
  } else if (have_rpm_) {
    e.speed = plant_.speed_of_rpm(rpm_);
    e.speed_source = SpeedSource::kRpm;
  } else {
    e.speed = 0.0;
    e.speed_source = SpeedSource::kNone;
  }
  return e;
}

}  // namespace lauv::autopilot
