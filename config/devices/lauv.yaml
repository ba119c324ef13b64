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
    white_sigma: 0.00044      # per sample: noise density N = 6.2e-5 rad/s/sqrt(Hz) (0.0036 deg/s/sqrt(Hz)) x sqrt(50 Hz)
    bias_sigma: 0.00017       # turn-on bias, 0.01 deg/s
    bias_walk_sigma: 0.0000039  # wanders by the 8 deg/h bias instability in about 100 s
  accelerometer:              # per axis, m/s^2
    white_sigma: 0.0049       # per sample: N = 6.9e-4 m/s^2/sqrt(Hz) (71 ug/sqrt(Hz)) x sqrt(50 Hz)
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
  # heading: no error of its own: DUNE's GX3 driver reports the AHRS yaw as the heading
  # (psi_magnetic = psi), so the heading carries the yaw's error above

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
  atmospheric_pressure_pa: 101325.0  # the true atmosphere (ISA); subtracted until the zeroing
  driver_water_density: 1025.0  # DUNE Sensors.Keller "Water Density" (a6xx/keller.ini)
  driver_gravity: 9.80665     # DUNE's Math::c_gravity
  zero_at_surface_m: 0.15     # DUNE zeroes the Keller at the surface: the CB within the hull diameter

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
  vdop: 1.3                   # reported with a fix
  horizontal_accuracy_m: 0    # hAcc reported with a fix; 0: the horizontal errors' 1 sigma (3.0 m)
  vertical_accuracy_m: 0      # vAcc reported with a fix; 0: the vertical error's sigma (3.6 m)
  horizontal:                 # north and east error, m
    white_sigma: 0.7
    bias_sigma: 2.0           # with white: sigma 2.1 m per axis, CEP 2.5 m
    bias_walk_sigma: 0.05
  vertical:                   # down error, m
    white_sigma: 1.0
    bias_sigma: 3.5
    bias_walk_sigma: 0.08
  speed:                      # speed over ground, m/s
    white_sigma: 0.1          # 0.1 m/s velocity accuracy (u-blox 6)
  course:                     # course over ground, rad
    white_sigma: 0.0087       # 0.5 deg heading accuracy (u-blox 6; meaningless when stopped)

lbl:                          # WHOI Micro-Modem ranging to LBL transponders (DUNE Sensors.MLBL)
  timing:
    period_s: 3.0             # ping period: all beacons at once, reported when the window closes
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
  turnaround_s: 0.02          # transponder reply delay, s (DUNE's MLBL turnaround)
  min_depth_m: 0.5            # no reply with the vehicle shallower, m
  max_range_m: 1485.0         # no reply from farther: the listening window (2 s at 1500 m/s), m
  reply_loss: 0.05            # probability that a reply is lost (multipath, noise)
  outlier_probability: 0.05   # probability that a reply is an outlier (DUNE simulator's bad ranges)
  outlier_max_m: 50.0         # an outlier is longer by up to this, m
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
  min_altitude_m: 0.3         # a beam returns from this altitude, m
  max_altitude_m: 110.0       # up to this altitude, m
  beam_angle_deg: 30.0        # Janus X, each beam 30 deg from the vertical
  velocity:                   # per axis, m/s over ground
    white_sigma: 0.004        # single-ping noise at 5 Hz
    bias_sigma: 0.001         # the "+-1 mm/s" term
    scale_factor: 0.002       # a share of the "1 % of speed" term as a calibration error
  altitude:                   # each beam's range, m (the altitude averages the beams)
    white_sigma: 0.02
    quantisation: 0.01

echo_sounder:                 # Imagenex 852, looking ahead (DUNE Sensors.Imagenex852, a6xx/imagenex852.ini)
  timing:
    rate_hz: 5                # "Sampling Frequency = 5"
    phase_ticks: 9
    latency_s: 0.09           # 47 ms of wire below plus the 40 ms echo window of the 30 m range setting
    jitter: uniform
    jitter_s: 0.005
    dropout: 0.0              # no echo is not a loss: the device reads its range setting
    link:                     # DUNE: Sensors.Imagenex852, 115200 baud (c_uart_baud)
      baud: 115200
      mode: poll
      request_bytes: 27       # the switch command
      reply_bytes: 513        # header and 500 data points
  position_m: [1.0, 0.0, 0.0]       # "Sonar position = 1, 0, 0"
  orientation_deg: [0.0, 0.0, 0.0]  # "Sonar orientation = 0, 0, 0": ahead
  beam_width_deg: 10.0        # DUNE's c_beam_width
  min_range_m: 0.15           # DUNE's c_min_range: a nearer echo is no echo
  max_range_m: 30.0           # "Range = 30": read when nothing returns
  min_depth_m: 0.2            # not used at the surface ("Use Device at Surface = false")
  range:                      # m
    white_sigma: 0.02
    quantisation: 0.01        # the 852 sends its profile range in cm

ctd:                          # RBR XR-620 CTD (LSTS DUNE: Sensors.XR620CTD, 19200 baud serial), at the CB
  timing:
    rate_hz: 5                # the XR-620 samples at up to 6 Hz (DUNE's own CTD simulator runs at 6 Hz);
                              # 6 Hz is not a whole number of 100 Hz ticks, 5 Hz is
    phase_ticks: 11
    latency_s: 0.025          # a 22-byte frame takes 11.5 ms at 19200 baud, plus conversion
    jitter: uniform
    jitter_s: 0.005
    dropout: 0.0
    link:                     # DUNE: Sensors.XR620CTD, 19200 baud (a6xx/xr620ctd.ini)
      baud: 19200
      mode: stream
      reply_bytes: 22         # one binary frame: 3 sync, "TIM", 15 data bytes, checksum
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
