#include "lauv/model/actuator_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace lauv::model {

double ThrusterDynamics::step(double rpm, double command, double dt) const {
  const double setpoint = std::clamp(command, -1.0, 1.0) * p_.max_rpm;
  const double alpha = -std::expm1(-dt / p_.time_constant);  // 1 − e^(−dt/T), exact for small dt
  return rpm + (setpoint - rpm) * alpha;
}

double ThrusterDynamics::thrust(double rpm) const {
  const double n = rpm / p_.max_rpm;
  return p_.max_thrust * n * std::abs(n);
}

double ThrusterDynamics::command_for_thrust(double thrust_n) const {
  const double ratio = std::clamp(thrust_n / p_.max_thrust, -1.0, 1.0);
  return std::copysign(std::sqrt(std::abs(ratio)), ratio);
}

double FinServoDynamics::step(double angle, double setpoint, double dt) const {
  const double target = std::clamp(setpoint, -p_.max_angle, p_.max_angle);
  const double max_move = p_.max_rate * dt;
  return angle + std::clamp(target - angle, -max_move, max_move);
}

double FinServoDynamics::step(double angle, double setpoint, double dt,
                              const FinHealth& health) const {
  const double limit = std::min(p_.max_angle, health.max_angle);
  const double target = health.jammed ? health.jam_angle : std::clamp(setpoint, -limit, limit);
  const double max_move = std::min(p_.max_rate, health.max_rate) * dt;
  return angle + std::clamp(target - angle, -max_move, max_move);
}

ActuatorDynamics::ActuatorDynamics(const VehicleParams& params)
    : thruster_(params.thruster), servo_(params.fins), max_angle_(params.fins.max_angle) {}

void ActuatorDynamics::set_command(const ActuatorCommand& command) {
  if (std::isfinite(command.thruster))
    command_.thruster = std::clamp(command.thruster, -1.0, 1.0);
  for (int i = 0; i < kFinCount; ++i) {
    const double a = command.fin_angle[i];
    if (std::isfinite(a))
      command_.fin_angle[i] = std::clamp(a, -max_angle_, max_angle_);
  }
}

void ActuatorDynamics::step(double dt) {
  const ThrusterHealth& t = health_.thruster;
  if (t.stuck)
    state_.rpm = t.stuck_rpm;
  else
    state_.rpm = thruster_.step(state_.rpm, t.dead ? 0.0 : command_.thruster, dt);
  for (int i = 0; i < kFinCount; ++i) {
    state_.fin_angle[i] = servo_.step(state_.fin_angle[i], command_.fin_angle[i], dt,
                                      health_.fins[static_cast<std::size_t>(i)]);
  }
}

ActuationInput ActuatorDynamics::actuation() const {
  ActuationInput in;
  in.propeller_thrust = thruster_.thrust(state_.rpm) * health_.thruster.efficiency;
  in.fin_angle = state_.fin_angle;
  return in;
}

}  // namespace lauv::model
