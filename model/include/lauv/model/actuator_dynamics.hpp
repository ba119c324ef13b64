// Actuator dynamics of one vehicle (shared/spec/lauv-model.md §3): the
// thruster (command → rpm through a first-order lag → thrust) and the four fin
// servos (saturation and rate limit). They turn what the control software
// commands into what the hull feels, and are stepped with the world.
//
// Commands are checked at this level too: a non-finite command is ignored
// (the previous one stays in force) and an out-of-range one is saturated; the
// actuator drivers reject and count such commands before they get here.
#pragma once

#include "lauv/model/types.hpp"
#include "lauv/model/vehicle_params.hpp"

namespace lauv::model {

/// What the control software asks of the actuators.
struct ActuatorCommand {
  double thruster = 0.0;  // normalised command, [-1, 1]
  FinAngles fin_angle{};  // servo setpoints, rad
};

/// The actuators' physical state.
struct ActuatorState {
  double rpm = 0.0;       // propeller speed, rpm (signed)
  FinAngles fin_angle{};  // actual fin deflections, rad
};

class ThrusterDynamics {
 public:
  explicit ThrusterDynamics(const ThrusterParams& p) : p_(p) {}
  /// Advances the rpm by dt under a command held constant over the step. The
  /// lag is discretised exactly (n += (n_set − n)(1 − e^(−dt/T))), so the
  /// result is stable for any dt.
  double step(double rpm, double command, double dt) const;
  /// X_prop = T_max · (n/n_max) · |n/n_max|.
  double thrust(double rpm) const;
  /// The command whose steady-state thrust is `thrust_n` (saturated to ±T_max).
  double command_for_thrust(double thrust_n) const;

 private:
  ThrusterParams p_;
};

class FinServoDynamics {
 public:
  explicit FinServoDynamics(const FinParams& p) : p_(p) {}
  /// Moves the angle toward the saturated setpoint by at most max_rate·dt.
  double step(double angle, double setpoint, double dt) const;

 private:
  FinParams p_;
};

/// The thruster and four servos of one vehicle, with their state.
class ActuatorDynamics {
 public:
  explicit ActuatorDynamics(const VehicleParams& params);

  /// Sets the command in force from now on. Non-finite entries are ignored
  /// (the previous value of that entry stays); the thruster command is clamped
  /// to [-1, 1] and fin setpoints to ±max_angle.
  void set_command(const ActuatorCommand& command);
  const ActuatorCommand& command() const { return command_; }

  /// Advances rpm and fin angles by dt.
  void step(double dt);

  const ActuatorState& state() const { return state_; }
  void set_state(const ActuatorState& s) { state_ = s; }
  /// What the hull feels now: propeller thrust and actual fin angles.
  ActuationInput actuation() const;

  const ThrusterDynamics& thruster() const { return thruster_; }

 private:
  ThrusterDynamics thruster_;
  FinServoDynamics servo_;
  double max_angle_;
  ActuatorCommand command_;
  ActuatorState state_;
};

}  // namespace lauv::model
