# lauvsimd configuration: one LAUV, real-time loop at 100 Hz.
# Every key except `vehicles` is optional; the values below are the defaults
# unless marked otherwise. Relative paths are relative to this file's folder.
# Check a file with: lauvsimd --config FILE --check-config   (exit 78 if invalid)

mode: realtime          # realtime | fast | lockstep (the command line's --mode overrides)
speed: 0                # fast mode: times real time; 0 = as fast as possible
duration: 0             # sim time to run, s; 0 = until stopped (SIGTERM / SIGINT)
seed: 1                 # master seed: every noise stream derives from it
# scenario: scenarios/dive.yaml   # timed actuator commands (none by default)

loop:
  period_ms: 10         # tick period: 100 Hz, the paper's 0.01 s step
  policy: fifo          # fifo | rr | other: scheduling of the loop thread only
  priority: 80          # 1..99 for fifo/rr; the unit's LimitRTPRIO must allow it
  # cpus: [1]           # pin the loop to these CPUs (isolcpus on the vehicle)
  overrun: skip         # skip: drop missed periods and keep phase | catch_up: run them late
  realtime: degrade     # required: refuse to start without SCHED_FIFO and locked memory
                        # degrade: say so loudly and run with what was granted
  lock_memory: true     # mlockall(MCL_CURRENT | MCL_FUTURE); the unit's LimitMEMLOCK must allow it
  heap_reserve_mb: 64   # heap prefaulted at start so later allocations do not fault
  stack_kb: 1024        # loop thread stack, prefaulted

world:
  integrator: ode       # ode (dWorldStep, the paper's Euler step) | rk4 (reference, no contacts)
  seabed_collision: false   # ODE contacts with the seabed (off, as in the paper)
  vehicle_collision: false  # ODE contacts between vehicles

environment:
  current:
    mean_ned: [0.0, 0.0, 0.0]  # constant current, NED, m/s
    sigma: 0.0                 # Gauss-Markov variation per axis, m/s (0: constant)
    time_constant: 300.0       # s
  seabed_depth: 40.0           # m below the NED origin (.inf: none); a solid bottom only with
                               # world.seabed_collision: true (the DVL and echo sounder range to it anyway)
  # seabed_slope: [0.0, 0.0]   # m of depth gained per m north, east (0, 0: flat)
  # obstacles:                 # spheres the echo sounder sees (the vehicle does not collide with them)
  #   - {center_ned: [60.0, 0.0, 5.0], radius: 2.0}
  # water_column:              # temperature and salinity against depth, for the CTD; linear
  #   - {depth: 0.0, temperature: 18.0, salinity: 35.70}   # between the points, constant beyond.
  #   - {depth: 10.0, temperature: 17.8, salinity: 35.70}  # The default (these points): a 10 m
  #   - {depth: 20.0, temperature: 14.5, salinity: 35.75}  # mixed layer, a thermocline to 30 m;
  #   - {depth: 30.0, temperature: 13.5, salinity: 35.80}  # an assumption, not a measured cast
  #   - {depth: 100.0, temperature: 13.0, salinity: 35.85}

vehicles:
  - name: lauv_1                     # letters, digits and _: it names the DDS topics
    vehicle_file: vehicles/lauv.yaml # the vehicle's parameters
    devices: devices/lauv.yaml       # its sensors and actuator drivers (absent: no sensors)
    origin:                          # WGS-84 position of this vehicle's NED origin
      latitude_deg: 41.1850          # Porto harbour, where the LAUV was developed
      longitude_deg: -8.7060
      altitude_m: 0.0
    initial:
      position: [0.0, 0.0, 0.5]      # NED position of the CB, m
      attitude_deg: [0.0, 0.0, 0.0]  # roll, pitch, yaw
      velocity: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]  # u v w (m/s) p q r (rad/s)
      rpm: 0.0                       # propeller

logging:
  level: info           # trace | debug | info | warn | error
  sink: auto            # auto (journal under systemd, else stderr) | console | file | journal
  # file: /var/log/lauvsim/lauvsimd.log   # for sink: file (LogsDirectory= of the unit)

telemetry:
  period_s: 1.0         # how often latency/load figures are logged, sent as STATUS= and published

dds:                    # the simulated drivers' topics (docs/topics.md)
  enabled: true         # false: no DDS at all (scenario-only runs)
  domain: 73            # DDS domain id; the controller must use the same
  # profile: cyclonedds/vehicle-local.xml  # Cyclone XML; default: built-in loopback profile
                        # (interface lo, no multicast, unicast discovery to 127.0.0.1)
  truth_rate_hz: 10     # ground truth per vehicle (topic <vehicle>/truth); divides the tick rate
  clock_rate_hz: 10     # lauvsim/clock outside lock-step (in lock-step: every tick)
  ros2: false           # true: also the ROS 2 topics, /clock, /tf, /<vehicle>/imu ... (docs/ros2.md)

lockstep:               # mode lockstep: advance only when every controller acknowledged the tick
  controllers: [autopilot]  # names the controllers put in their acknowledgements
  tick_timeout_s: 10    # a controller this late for a tick stops the run (exit 1), naming it
  start_timeout_s: 60   # for tick 0: time for the controllers to start
