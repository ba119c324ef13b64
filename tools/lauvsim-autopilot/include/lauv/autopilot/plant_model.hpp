// What the autopilot knows of the vehicle: the few numbers its feed-forward
// and limits need, not the simulator's model. Surge in steady level flight
// balances thrust against drag, X_prop = −(X_u u + X_u|u| u|u|) (spec §2.3),
// and the thruster gives X_prop = T_max (n/n_max)|n/n_max| (spec §3), so the
// steady-state speed follows from the rpm and the thrust a speed needs
// follows from the speed. Defaults are the LAUV's (config/vehicles/lauv.yaml).
#pragma once

#include "lauv/model/vehicle_params.hpp"

namespace lauv::autopilot {

struct PlantModel {
  double x_u = -2.4;                          // kg/s, linear surge damping
  double x_uu = -2.4;                         // kg/m, quadratic surge damping
  double max_thrust = 14.4;                   // N at max_rpm
  double max_rpm = 2500.0;                    // rpm at command 1
  double fin_max_angle = 0.4363323129985824;  // rad (25°): every fin command stays within

  /// The surge numbers, thruster and fin limit of a vehicle file.
  static PlantModel from_vehicle(const model::VehicleParams& p);

  /// X_prop of `rpm` (signed).
  double thrust_of_rpm(double rpm) const;
  /// Steady-state surge speed under the thrust of `rpm` (signed, 0 at 0).
  double speed_of_rpm(double rpm) const;
  /// Thrust that holds `speed` in steady level flight (signed).
  double thrust_for_speed(double speed) const;
  /// Normalised thruster command in [−1, 1] whose steady thrust is `thrust`.
  double command_for_thrust(double thrust) const;
};

}  // namespace lauv::autopilot
