#include "lauv/autopilot/control_laws.hpp"

#include <algorithm>
#include <cmath>

#include "lauv/model/config_validator.hpp"

namespace lauv::autopilot {

double Pid::update(double error, double error_rate, double dt, double feed_forward) {
  const double unintegrated = feed_forward + g_.kp * error + g_.kd * error_rate;
  const bool in_band = g_.integral_band <= 0.0 || std::abs(error) <= g_.integral_band;
  if (g_.ki != 0.0 && dt > 0.0 && in_band) {
    const double step = g_.ki * error * dt;
    const double trial = unintegrated + integral_ + step;
    // Clamping: integrate unless the output is already beyond a limit and
    // this step would push it further out.
    const bool winds_up = (trial > g_.out_max && step > 0.0) || (trial < g_.out_min && step < 0.0);
    if (!winds_up)
      integral_ = std::clamp(integral_ + step, -g_.integral_limit, g_.integral_limit);
  }
  return std::clamp(unintegrated + integral_, g_.out_min, g_.out_max);
}

std::string output_limits_problem(const PidGains& g, bool at_max) {
  if (at_max) {
    if (!(g.out_max > g.out_min))
      return "must be above out_min (" + model::config_number(g.out_min) + ")";
    return g.out_max < 0.0 ? "must be >= 0: the loop must be able to command 0 (neutral fins, no "
                             "thrust)"
                           : "";
  }
  return g.out_min > 0.0
             ? "must be <= 0: the loop must be able to command 0 (neutral fins, no thrust)"
             : "";
}

double SpeedController::update(double speed_ref, double speed, bool measured, double dt) {
  const double ff = plant_.command_for_thrust(plant_.thrust_for_speed(speed_ref));
  if (speed_ref <= 0.0) {  // stop: no thrust, and nothing stored for the next start
    pid_.reset();
    return std::clamp(0.0, pid_.gains().out_min, pid_.gains().out_max);
  }
  if (!measured)
    return std::clamp(ff + pid_.integral(), pid_.gains().out_min, pid_.gains().out_max);
  return pid_.update(speed_ref - speed, 0.0, dt, ff);
}

double DepthController::update(double depth_ref, const Estimate& e, double dt) {
  pitch_ref_ = depth_.update(depth_ref - e.depth, -e.depth_rate, dt);
  return pitch_.update(pitch_ref_ - e.pitch, -e.q, dt);
}

double HeadingController::update(double heading_ref, const Estimate& e, double dt) {
  const double error = std::clamp(wrap_pi(heading_ref - e.heading), -limit_, limit_);
  return pid_.update(error, -e.r, dt);
}

double RollController::update(const Estimate& e, double dt) {
  return pid_.update(-e.roll, -e.p, dt);
}

std::array<double, 4> allocate_fins(double ds, double dr, double da, double max_angle) {
  std::array<double, 4> f{dr + da, ds - da, dr - da, ds + da};
  for (double& x : f)
    x = std::isfinite(x) ? std::clamp(x, -max_angle, max_angle) : 0.0;
  return f;
}

}  // namespace lauv::autopilot
