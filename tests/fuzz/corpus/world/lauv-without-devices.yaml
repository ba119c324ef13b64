# LAUV (Light Autonomous Underwater Vehicle) -- the default vehicle.
#
# Every number is from shared/spec/lauv-model.md: section 2 (the paper of da Silva,
# Terra, Martins, de Sousa, MMAR 2007, with its decimal points restored) and section 3
# (actuator dynamics). SI units; angles are in degrees in this file (the unit is in the
# key name) and are converted to radians on loading.
#
# Frames: body x forward, y starboard, z down; the body origin is the centre of
# buoyancy (CB). Hydrodynamic coefficients are FORCE coefficients in SNAME notation:
# the force they produce is coefficient x state (X_u = -2.4 means a surge force -2.4*u).
#
# Every key is required and unknown keys are rejected (lauv::model::load_vehicle_file).

name: LAUV               # vehicle type name
water_density: 1000.0    # rho, kg/m^3 (the value the paper's formulas use)
gravity: 9.81            # g, m/s^2 (W = m*g)

mass:
  mass: 18.0                # m, kg
  weight: 176.58            # W = m*g, N
  buoyancy: 177.58          # B when fully submerged, N (W - B = -1 N: slightly buoyant)
  r_g: [0.0, 0.0, 0.01]     # CG relative to the CB in body axes, m (z_G = 0.01: CG below CB)
  I_x: 0.04                 # roll entry of M, kg*m^2 (rotational added mass folded in)
  I_y: 2.1                  # pitch entry of M, kg*m^2
  I_z: 2.1                  # yaw entry of M, kg*m^2

added_mass:                 # M_A = -diag(X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot)
  X_udot: -1.0              # surge added mass, kg
  Y_vdot: -16.0             # sway added mass, kg
  Z_wdot: -16.0             # heave added mass, kg
  K_pdot: 0.0               # roll added inertia, kg*m^2 (folded into I_x)
  M_qdot: 0.0               # pitch added inertia, kg*m^2 (folded into I_y)
  N_rdot: 0.0               # yaw added inertia, kg*m^2 (folded into I_z)

damping:
  linear:                   # force = coefficient * velocity
    X_u: -2.4               # surge, kg/s
    Y_v: -23.0              # sway, kg/s
    Z_w: -23.0              # heave, kg/s
    K_p: -0.3               # roll, kg*m^2/s
    M_q: -9.7               # pitch, kg*m^2/s
    N_r: -9.7               # yaw, kg*m^2/s
    Y_r: 11.5               # sway force from yaw rate, kg*m/s
    Z_q: -11.5              # heave force from pitch rate, kg*m/s
    M_w: 3.1                # pitch moment from heave velocity, kg*m/s
    N_v: -3.1               # yaw moment from sway velocity, kg*m/s
  quadratic:                # force = coefficient * x*|x|; X_uu stands for X_u|u|
    X_uu: -2.4              # X_u|u|, surge, kg/m
    Y_vv: -80.0             # Y_v|v|, sway, kg/m
    Z_ww: -80.0             # Z_w|w|, heave, kg/m
    K_pp: -0.0006           # K_p|p|, roll, kg*m^2
    M_qq: -9.1              # M_q|q|, pitch, kg*m^2
    N_rr: -9.1              # N_r|r|, yaw, kg*m^2
    Y_rr: 0.3               # Y_r|r|, sway force from yaw rate, kg*m
    Z_qq: -0.3              # Z_q|q|, heave force from pitch rate, kg*m
    M_ww: 1.5               # M_w|w|, pitch moment from heave velocity, kg
    N_vv: -1.5              # N_v|v|, yaw moment from sway velocity, kg

lift:                       # body + fin lift, force = coefficient * u * state
  Y_uv: -20.6               # sway force, kg/m (-10.96 body, -9.6 fins)
  Z_uw: -20.6               # heave force, kg/m (-10.96 body, -9.6 fins)
  Y_ur: 3.84                # sway force from yaw rate (fin lift), kg
  Z_uq: -3.84               # heave force from pitch rate (fin lift), kg
  M_uw: -6.0                # pitch moment, kg
  N_uv: 6.0                 # yaw moment, kg
  M_uq: -1.53               # pitch moment from pitch rate, kg*m
  N_ur: -1.53               # yaw moment from yaw rate, kg*m

fins:                       # four fins in "+" configuration: 0 top, 1 starboard, 2 bottom, 3 port
  Y_uudr: 9.6               # Y_uu(delta_r), sway force of the vertical pair, kg/(m*rad)
  Z_uuds: -9.6              # Z_uu(delta_s), heave force of the horizontal pair, kg/(m*rad)
  N_uudr: -3.84             # N_uu(delta_r), yaw moment of the vertical pair, kg/rad (= x_fin*Y_uudr)
  M_uuds: -3.84             # M_uu(delta_s), pitch moment of the horizontal pair, kg/rad (= -x_fin*Z_uuds)
  x_fin: -0.40              # fins' centre of pressure along x from the CB, m
  r_fin: 0.10               # radial distance of each fin's centre of pressure, m (assumed)
  max_angle_deg: 25.0       # servo saturation, +/- degrees (0.4363 rad)
  max_rate_deg_s: 333.0     # servo rate limit, degrees/s

thruster:
  max_rpm: 2500.0           # n_max, propeller rpm at command 1
  time_constant: 0.15       # first-order rpm lag, s
  max_thrust: 14.4          # T_max, thrust at n_max, N (top speed about 2 m/s)
  K_prop: -0.06             # induced roll moment per newton of thrust, m (K = K_prop*X_prop)

hull:
  length: 1.08              # L, m
  diameter: 0.15            # d, m
