// Actuator dynamics of one vehicle (shared/spec/lauv-model.md §3): the
// thruster (command → rpm through a first-order lag → thrust) and the four fin
// servos (saturation and rate limit). They turn what the control software
// commands into what the hull feels, and are stepped with the world.
//
// Commands are checked at this level too: a non-finite command is ignored
// (the previous one stays in force) and an out-of-range one is saturated; the
// actuator drivers reject and count such commands before they get here.
#pragma once

#include <array>
#include <limits>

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

/// What one fin servo can still do. Healthy: the vehicle's own limits.
/// Fault injection (drivers/vehicle_faults.hpp) lowers them; the model obeys.
struct FinHealth {
  bool jammed = false;     // drives to jam_angle at its rate and holds it, whatever is commanded
  double jam_angle = 0.0;  // rad
  double max_angle = std::numeric_limits<double>::infinity();  // rad: a reduced range
  double max_rate = std::numeric_limits<double>::infinity();   // rad/s: a slower servo
};

/// What the thruster can still do.
struct ThrusterHealth {
  double efficiency = 1.0;  // thrust × this: a fouled or damaged propeller, [0, 1]
  bool stuck = false;       // rpm held at stuck_rpm, whatever is commanded
  double stuck_rpm = 0.0;
  bool dead = false;  // the motor gives nothing: rpm decays to 0 through its lag
};

struct ActuatorHealth {
  ThrusterHealth thruster;
  std::array<FinHealth, kFinCount> fins{};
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
  /// The same within what a degraded servo can still do.
  double step(double angle, double setpoint, double dt, const FinHealth& health) const;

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

  /// What the actuators can still do from now on (healthy by default).
  void set_health(const ActuatorHealth& health) { health_ = health; }
  const ActuatorHealth& health() const { return health_; }

  /// Advances rpm and fin angles by dt, within their health.
  void step(double dt);

  const ActuatorState& state() const { return state_; }
  void set_state(const ActuatorState& s) { state_ = s; }
  /// What the hull feels now: propeller thrust (× its efficiency) and actual fin angles.
  ActuationInput actuation() const;

  const ThrusterDynamics& thruster() const { return thruster_; }

 private:
  ThrusterDynamics thruster_;
  FinServoDynamics servo_;
  double max_angle_;
  ActuatorCommand command_;
  ActuatorState state_;
  ActuatorHealth health_;
};

}  // namespace lauv::model
