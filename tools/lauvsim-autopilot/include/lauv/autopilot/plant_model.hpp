// What the autopilot knows of the vehicle: the few numbers its feed-forward
// and limits need, not the simulator's model. Surge in steady level flight
// balances thrust against drag, X_prop = −(X_u u + X_u|u| u|u|) (spec §2.3),
// and the thruster gives X_prop = T_max (n/n_max)|n/n_max| (spec §3), so the
// steady-state speed follows from the rpm and the thrust a speed needs
// follows from the speed. Defaults are the LAUV's (config/vehicles/lauv.yaml);
// the controller file's plant section (controller_file.hpp) or a vehicle file
// (from_vehicle) gives another vehicle's. Its keys are declared below, named
// as in the vehicle file.
#pragma once

#include <string>

#include "lauv/model/config_field.hpp"
#include "lauv/model/vehicle_params.hpp"

namespace lauv::autopilot {

struct PlantModel {
  double x_u = -2.4;                             // kg/s, linear surge damping
  double x_uu = -2.4;                            // kg/m, quadratic surge damping
  double max_thrust = 14.4;                      // N at max_rpm
  double max_rpm = 2500.0;                       // rpm at command 1
  double fin_max_angle = 25.0 * model::kDegree;  // rad: every fin command stays within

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

/// "" unless the surge damping is zero altogether (then no speed is steady).
std::string surge_damping_problem(const PlantModel& p);

inline constexpr const char* kDissipates =
    "surge damping must dissipate: a positive coefficient would inject energy (SNAME sign "
    "convention, as in the vehicle file)";

template <class A>
void serialize(A& a, PlantModel& p) {
  using model::above;
  using model::at_most;
  a.field("X_u", p.x_u,
          {.unit = "kg/s",
           .range = at_most(0),
           .why = kDissipates,
           .doc = "linear surge damping (the vehicle file's damping.linear.X_u)"});
  a.field("X_uu", p.x_uu,
          {.unit = "kg/m",
           .range = at_most(0),
           .why = kDissipates,
           .doc = "quadratic surge damping X_u|u| (damping.quadratic.X_uu)"});
  a.rule("X_uu", [&](const auto&) { return surge_damping_problem(p); });
  a.field("max_thrust", p.max_thrust,
          {.unit = "N", .range = above(0), .doc = "T_max at max_rpm (thruster.max_thrust)"});
  a.field("max_rpm", p.max_rpm,
          {.unit = "rpm", .range = above(0), .doc = "n_max, at command 1 (thruster.max_rpm)"});
  a.field("fin_max_angle_deg", p.fin_max_angle,
          {.unit = "deg",
           .range = {0, 90, true, true},
           .scale = model::kDegree,
           .doc = "every fin command is clamped to ±this (fins.max_angle_deg)"});
}

}  // namespace lauv::autopilot
