#include "lauv/autopilot/plant_model.hpp"

#include <algorithm>
#include <cmath>

namespace lauv::autopilot {

PlantModel PlantModel::from_vehicle(const model::VehicleParams& p) {
  PlantModel m;
  m.x_u = p.linear_damping.X_u;
  m.x_uu = p.quadratic_damping.X_uu;
  m.max_thrust = p.thruster.max_thrust;
  m.max_rpm = p.thruster.max_rpm;
  m.fin_max_angle = p.fins.max_angle;
  return m;
}

std::string surge_damping_problem(const PlantModel& p) {
  return p.x_u == 0.0 && p.x_uu == 0.0
             ? "X_u and X_uu cannot both be 0: without drag no speed is steady (the feed-forward "
               "and the speed from the rpm need it)"
             : "";
}

double PlantModel::thrust_of_rpm(double rpm) const {
  const double n = rpm / max_rpm;
  return max_thrust * n * std::abs(n);
}

double PlantModel::speed_of_rpm(double rpm) const {
  // |T| = a u² + b u with a = −X_u|u|, b = −X_u (both ≥ 0): the positive root.
  const double t = std::abs(thrust_of_rpm(rpm));
  const double a = -x_uu;
  const double b = -x_u;
  double u = 0.0;
  if (a > 0.0)
    u = (-b + std::sqrt(b * b + 4.0 * a * t)) / (2.0 * a);
  else if (b > 0.0)
    u = t / b;
  return rpm < 0.0 ? -u : u;
}

double PlantModel::thrust_for_speed(double speed) const {
  return -(x_u * speed + x_uu * speed * std::abs(speed));
}

double PlantModel::command_for_thrust(double thrust) const {
  const double f = std::clamp(thrust / max_thrust, -1.0, 1.0);
  return f < 0.0 ? -std::sqrt(-f) : std::sqrt(f);
}

}  // namespace lauv::autopilot
