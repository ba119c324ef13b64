# lauv-controller: the example autopilot's gains and plant numbers for the
# LAUV (docs/autopilot.md derives them). The same values are compiled into
# lauvsim-autopilot as its defaults, and a test checks this file against
# them, so the two cannot drift apart.
#
# Named by a mission's `controller:` key (relative to the mission file), or by
# lauvsim-autopilot --controller FILE, which wins over the mission's key. To
# fly another vehicle, copy this file, change the numbers and name it there.
#
# Every loop is out = kp e + ki ∫e dt + kd ė, e = reference − measurement, and
# a gain's sign says which way the actuator acts (control_laws.hpp): the
# depth, pitch and heading gains are <= 0, the roll and speed gains >= 0.
# Every key is optional (absent: the LAUV's value); unknown keys are refused.

name: LAUV

speed:                  # m/s -> thruster command in [0, 1], around the feed-forward
  kp: 0.15              # per m/s
  ki: 0.05              # per m
  kd: 0.0               # no effect (no measured acceleration)
  integral_limit: 0.15  # bound of |ki ∫e|
  out_min: 0.0
  out_max: 1.0
  integral_band: 0.0    # m/s; 0: integrate always

depth:                  # m -> pitch reference, rad (the outer loop)
  kp: -0.2              # rad/m
  ki: -0.02             # rad/(m s)
  kd: -0.1              # rad s/m
  integral_limit: 0.05  # rad
  out_min: -0.349       # rad: ±20° of pitch at most
  out_max: 0.349
  integral_band: 0.5    # m: the integrator trims only the last half metre

pitch:                  # rad -> elevator δs, rad (the inner loop)
  kp: -1.2
  ki: -0.3              # 1/s
  kd: -0.4              # s
  integral_limit: 0.15  # rad (finds the -0.02 rad trim of level flight)
  out_min: -0.29        # rad: the elevator's share of the 25° fin limit
  out_max: 0.29
  integral_band: 0.0

heading:                # rad -> rudder δr, rad
  kp: -0.6
  ki: 0.0
  kd: -0.6              # s
  integral_limit: 0.0
  out_min: -0.29
  out_max: 0.29
  integral_band: 0.0
  error_limit: 0.6      # rad: the error is saturated first (a bounded rate of turn)

roll:                   # rad -> roll demand δa, rad (holds the wings level)
  kp: 0.4
  ki: 0.4               # 1/s
  kd: 0.02              # s
  integral_limit: 0.14  # rad
  out_min: -0.14        # rad: rudder or elevator 0.29 + roll 0.14 stay within 0.436
  out_max: 0.14
  integral_band: 0.0

plant:                  # what the controller knows of the vehicle (config/vehicles/lauv.yaml);
                        # lauvsim-autopilot --vehicle-file replaces this section
  X_u: -2.4             # kg/s, linear surge damping
  X_uu: -2.4            # kg/m, quadratic surge damping
  max_thrust: 14.4      # N at max_rpm
  max_rpm: 2500.0       # rpm at command 1
  fin_max_angle_deg: 25.0   # every fin command within ±25°
