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

#devices
# LAUV device file: the simulated sensors of one vehicle and the timing of its actuator
# drivers. lauvsimd reads it per vehicle (`devices: devices/lauv.yaml` in lauvsimd.yaml).
#
# A sensor whose section is absent is not simulated. Inside a section only `timing` (and
# `beacons` for lbl) is required: an absent noise key is 0 (no such error term), any other
# absent key takes the built-in default listed in docs/drivers.md. Unknown keys, wrong types,
# negative sigmas, probabilities outside [0, 1] and rates that are not a whole number of loop
# ticks are refused with the file, line and key.
#
# Where each number comes from: docs/drivers.md ("typical datasheet value for this class"
# where no exact datasheet figure is cited). SI units; angles in rad, angular rates in rad/s.
#
# Every sensor has:
#   timing:
#     rate_hz | period_s    output rate, or its period (exactly one); must be a whole number
#                           of loop ticks (at 100 Hz: 100, 50, 25, 20, 10, 5, 4, 2, 1, 0.5 Hz ...)
#     phase_ticks           first sample at this tick, then every period (spreads the load)
#     latency_s             constant part of the latency (sampling to hand-over)
#     jitter                none | normal | uniform | exponential | histogram
#     jitter_s              normal: sigma (total latency truncated at 0); uniform: width
#                           [0, width); exponential: mean
#     histogram             for jitter: histogram: a file `latency_us count...` (cyclictest -h
#                           output), relative to this file; added to latency_s
#     dropout               probability that a sample is lost (nothing is published)
#     link                  the serial line, for a device on one: baud, mode (poll | stream),
#                           request_bytes (poll), reply_bytes; latency_s below its wire time,
#                           (request + reply) x 10 bits / baud, is refused
#   noise channels, each with (all default 0):
#     white_sigma           sigma of the white noise of each sample
#     bias                  constant bias (mean of the turn-on bias)
#     bias_sigma            sigma of the turn-on bias, drawn once per run
#     bias_walk_sigma       bias random walk, unit per sqrt(s)
#     scale_factor          scale factor error s: output (1 + s) x
#     quantisation          output resolution (0: none)

imu:                          # MicroStrain 3DM-GX3-25 AHRS (DUNE's LAUV hardware lists), at the CB, body axes
  timing:
    rate_hz: 50               # the LAUV's AHRS output rate
    phase_ticks: 0
    latency_s: 0.008          # the 6.9 ms of wire below, plus the device's turnaround (assumed 1 ms)
    jitter: normal
    jitter_s: 0.0005
    dropout: 0.0
    link:                     # DUNE: Sensors.Microstrain3DMGX3 polls, uart at 115200 (a6xx/microstrain3dmgx3.ini)
      baud: 115200
      mode: poll
      request_bytes: 1        # the data request (src/Sensors/Microstrain3DMGX3)
      reply_bytes: 79         # its reply, CMD_DATA_SIZE
  gyro:                       # per axis, rad/s
    white_sigma: 0.00044      # 0.005 deg/s/sqrt(Hz) noise density over a 25 Hz bandwidth
    bias_sigma: 0.00017       # turn-on bias, 0.01 deg/s
    bias_walk_sigma: 0.0000039  # wanders by the 8 deg/h bias instability in about 100 s
  accelerometer:              # per axis, m/s^2
    white_sigma: 0.0049       # 100 ug/sqrt(Hz) over 25 Hz
    bias_sigma: 0.0196        # turn-on bias, 2 mg
    bias_walk_sigma: 0.00004  # wanders by the 0.04 mg bias instability in about 100 s
    scale_factor: 0.0         # calibrated
  roll_pitch:                 # AHRS roll and pitch, rad
    white_sigma: 0.0017       # 0.1 deg
    bias_sigma: 0.0035        # 0.2 deg: about the +-0.25 deg accuracy together
  yaw:                        # AHRS yaw, rad
    white_sigma: 0.0017       # 0.1 deg
    bias_sigma: 0.0122        # 0.7 deg: about the +-0.8 deg heading accuracy together
    bias_walk_sigma: 0.0001   # magnetic disturbances drift it slowly
  heading:                    # compass heading, rad (its own error)
    white_sigma: 0.0035       # 0.2 deg
    bias_sigma: 0.0140        # 0.8 deg

depth:                        # Keller Series 33X class pressure transducer, 0-20 bar abs
  timing:
    rate_hz: 10
    phase_ticks: 1            # not on the IMU's ticks
    latency_s: 0.016          # the 14.6 ms of wire below, plus the conversion (assumed 1.4 ms)
    jitter: uniform
    jitter_s: 0.002
    dropout: 0.0
    link:                     # DUNE: Sensors.Keller, uart at 9600 (a6xx/keller.ini); Keller bus protocol
      baud: 9600
      mode: poll
      request_bytes: 5        # read channel
      reply_bytes: 9
  pressure:                   # Pa
    white_sigma: 20.0         # about 2 mm of water
    bias_sigma: 500.0         # 0.025 %FS of 20 bar: about 5 cm of water
    quantisation: 40.0        # 0.002 %FS resolution of 20 bar
  atmospheric_pressure_pa: 101325.0  # also what the driver subtracts
  driver_water_density: 0     # what the driver assumes, kg/m^3; 0: the vehicle file's rho

gps:                          # u-blox 6 receiver (EVK-6H, DUNE's LAUV hardware lists), antenna on the tail mast
  timing:
    rate_hz: 1                # NMEA/UBX navigation rate (up to 5 Hz is whole ticks too)
    phase_ticks: 3
    latency_s: 0.05           # navigation solution and serial output (assumed); the wire alone is 33 ms
    jitter: normal
    jitter_s: 0.01
    dropout: 0.0
    link:                     # DUNE: Sensors.GPS, uart at 57600 (a6xx/gps-lc2m.ini)
      baud: 57600
      mode: stream
      reply_bytes: 190        # VTG, ZDA and PUBX,00 of one epoch, about 40 + 38 + 111 bytes
  antenna_height_m: 0.1       # antenna above the CB, body -z, m
  max_antenna_depth_m: 0.5    # fix only with the antenna within this depth of the surface, m
  time_to_first_fix_s: 5.0    # after each surfacing (and at start), s
  satellites: 9               # reported with a fix
  hdop: 0.9                   # reported with a fix
  horizontal:                 # north and east error, m
    white_sigma: 0.7
    bias_sigma: 2.0           # with white: sigma 2.1 m per axis, CEP 2.5 m
    bias_walk_sigma: 0.05
  vertical:                   # down error, m
    white_sigma: 1.0
    bias_sigma: 3.5
    bias_walk_sigma: 0.08
  speed:                      # speed over ground, m/s
    white_sigma: 0.05         # 0.05 m/s velocity accuracy
  course:                     # course over ground, rad
    white_sigma: 0.0052       # 0.3 deg heading accuracy (meaningless when stopped, as on a real receiver)

lbl:                          # acoustic modem ranging to LBL transponders
  timing:
    period_s: 2.0             # ping period: one beacon per ping, in turn
    phase_ticks: 5
    latency_s: 0.025          # modem to driver after the reply: its $SNTTA line, 23 ms of wire below
    jitter: none
    dropout: 0.0
    link:                     # DUNE: Sensors.MLBL, the modem's serial port at 19200 (a6xx/micromodem.ini)
      baud: 19200
      mode: stream
      reply_bytes: 45         # one $SNTTA travel-time line, about 45 bytes
  beacons:                    # placeholders: set the transponders of your mission
    - id: 1
      position_ned: [100.0, 0.0, 3.0]     # m from the vehicle's NED origin
    - id: 2
      position_ned: [0.0, 100.0, 3.0]
  sound_speed: 1500.0         # m/s
  turnaround_s: 0.05          # transponder reply delay, s
  min_depth_m: 0.5            # no reply with the vehicle shallower, m
  max_range_m: 1000.0         # no reply from farther, m
  reply_loss: 0.05            # probability that a reply is lost (multipath, noise)
  range:                      # one-way range, m
    white_sigma: 0.3
    scale_factor: 0.0         # a wrong sound speed would show here (e.g. 0.003 for 5 m/s)

dvl:                          # LinkQuest NavQuest 600 Micro / Nortek DVL1000 class
  timing:
    rate_hz: 5
    phase_ticks: 7
    latency_s: 0.02
    jitter: normal
    jitter_s: 0.005
    dropout: 0.01             # pings without a valid return
  min_altitude_m: 0.3         # bottom lock from this altitude, m
  max_altitude_m: 110.0       # up to this altitude, m
  velocity:                   # per axis, m/s over ground
    white_sigma: 0.004        # single-ping noise at 5 Hz
    bias_sigma: 0.001         # the "+-1 mm/s" term
    scale_factor: 0.002       # a share of the "1 % of speed" term as a calibration error
  altitude:                   # m
    white_sigma: 0.02
    quantisation: 0.01

altimeter:                    # Imagenex 852 class echo sounder, beam along body +z
  timing:
    rate_hz: 5
    phase_ticks: 9
    latency_s: 0.09           # 47 ms of wire below plus the 40 ms echo window of DUNE's 30 m range setting
    jitter: uniform
    jitter_s: 0.005
    dropout: 0.01             # pings without an echo
    link:                     # DUNE: Sensors.Imagenex852, uart at 115200 ([852] manual p. 2)
      baud: 115200
      mode: poll
      request_bytes: 27       # the switch command
      reply_bytes: 513        # header and 500 data points
  min_range_m: 0.3            # beam range window, m
  max_range_m: 50.0
  altitude:                   # m
    white_sigma: 0.02
    quantisation: 0.01        # range resolution

ctd:                          # RBR XR-620 CTD (LSTS DUNE: Sensors.XR620CTD, 19200 baud serial), at the CB
  timing:
    rate_hz: 5                # the XR-620 samples at up to 6 Hz (DUNE's own CTD simulator runs at 6 Hz);
                              # 6 Hz is not a whole number of 100 Hz ticks, 5 Hz is
    phase_ticks: 11
    latency_s: 0.025          # a sample line of about 40 bytes takes 21 ms at 19200 baud, plus conversion
    jitter: uniform
    jitter_s: 0.005
    dropout: 0.0
    link:                     # DUNE: Sensors.XR620CTD, 19200 baud (a6xx/xr620ctd.ini)
      baud: 19200
      mode: stream
      reply_bytes: 40         # one sample line (assumed length)
  conductivity:               # S/m
    white_sigma: 0.0001       # our assumption: a tenth of the accuracy, sample to sample
    bias_sigma: 0.0003        # +-0.003 mS/cm accuracy of RBR's inductive cell (RBR product page)
  temperature:                # degrees C
    white_sigma: 0.0005       # our assumption
    bias_sigma: 0.002         # +-0.002 C, the accuracy quoted for RBR's marine thermistor
  pressure:                   # Pa
    white_sigma: 20.0         # our assumption, as the depth sensor's
    bias_sigma: 1000.0        # +-0.05 %FS of a 20 bar range
  atmospheric_pressure_pa: 101325.0  # also what the driver subtracts

actuators:                    # the actuator drivers (thruster, fins)
  command_timeout_s: 0.5      # no command for this long: the failsafe stops the thruster and
                              # centres the fins; 0: no failsafe
  thruster_feedback_rate_hz: 10   # thruster state (rpm) publication rate
  fin_feedback_rate_hz: 10        # fin state (angles) publication rate
