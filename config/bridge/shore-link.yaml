# lauvsim-bridge's default profile (docs/shore.md): what the shore sees of
# the vehicle over a radio link, and the abort back.
vehicle: lauv_1          # the daemon's vehicle name: topics are <vehicle>/<device>

vehicle_side:            # the daemon's domain, on the vehicle's own computer
  domain: 73             # lauvsimd's dds.domain
  profile: ../cyclonedds/vehicle-local.xml   # relative to this file

shore_side:              # the radio link's domain
  domain: 74             # must differ from the vehicle's
  profile: ../cyclonedds/shore-link.xml      # set the shore address in there

# Serialized (CDR) payload, bytes per second, both directions together (a
# radio modem shares its air time). 1000 B/s for a 19.2 kbit/s modem (2400
# B/s raw): the rest is left to the UDP/IP and RTPS headers (about 80 B per
# sample), the acknowledgements of the latched writers and discovery
# (docs/shore.md). The topics below need 842 B/s: truth 204 + depth 60 + gps
# 100 + dvl 84 + thruster/state 84 + fins/state 132 + telemetry 144 B per
# sample at 1 Hz, and lbl 68 B at 0.5 Hz.
budget_bytes_per_s: 1000
report_period_s: 10      # how often the bytes/s line is logged

# Vehicle to shore: each topic's newest sample, at most rate_hz. shore_qos:
# latched (default: reliable, keep-last 1, transient-local, a console that
# starts late sees the last value at once) or best_effort.
to_shore:
  - {topic: truth, rate_hz: 1}              # the state (position, attitude, velocities)
  - {topic: depth, rate_hz: 1}              # the depth sensor, as the vehicle measures it
  - {topic: gps, rate_hz: 1}                # sensor health: fix, satellites
  - {topic: dvl, rate_hz: 1}                # sensor health: bottom lock
  - {topic: lbl, rate_hz: 0.5}              # one range per 2 s ping, each beacon in turn
  - {topic: thruster/state, rate_hz: 1}     # actuator mode, rpm, accepted/rejected
  - {topic: fins/state, rate_hz: 1}
  - {topic: lauvsim/telemetry, rate_hz: 1}  # the daemon's load and latency figures

# Shore to vehicle: written on the vehicle side with the catalogue's QoS.
to_vehicle:
  - {topic: abort, rate_hz: 5}
