# Fault injection (docs/faults.md): the open-loop dive of dive.yaml with one
# fault of each kind. Times are sim time, s; a fault without duration lasts to
# the end of the run.
#   lauvsimd --config config/lauvsimd.yaml --mode fast --duration 35 \
#     --scenario config/scenarios/every-fault.yaml --record faults.mcap
commands:
  - {t: 0.0, vehicle: lauv_1, thruster: 0.77}
  - {t: 5.0, vehicle: lauv_1, fins_deg: [0, 8, 0, 8]}
  - {t: 15.0, vehicle: lauv_1, fins_deg: [0, 0, 0, 0]}
  - {t: 20.0, vehicle: lauv_1, fins_deg: [0, -8, 0, -8]}
  - {t: 28.0, vehicle: lauv_1, fins_deg: [0, 0, 0, 0]}
  - {t: 30.0, vehicle: lauv_1, thruster: 0.0}
faults:
  # sensors: what the drivers publish (the ground truth is never faulted)
  - {t: 6, duration: 4, vehicle: lauv_1, kind: stuck, device: depth}
  - {t: 8, duration: 6, vehicle: lauv_1, kind: bias, device: imu, field: heading, bias: 0.1}
  - {t: 10, vehicle: lauv_1, kind: drift, device: imu, field: angular_velocity, element: 2, drift: 0.001}
  - {t: 12, duration: 4, vehicle: lauv_1, kind: noise, device: depth, sigma: 0.2}
  - {t: 14, duration: 6, vehicle: lauv_1, kind: spikes, device: dvl, field: velocity, magnitude: 1.5, spike_rate: 0.5}
  - {t: 16, duration: 3, vehicle: lauv_1, kind: dropout, device: ctd}
  - {t: 18, duration: 4, vehicle: lauv_1, kind: delay, device: depth, delay: 0.4}
  - {t: 20, duration: 4, vehicle: lauv_1, kind: invalid, device: echo_sounder}
  - {t: 22, duration: 4, vehicle: lauv_1, kind: no_fix, device: dvl}
  # actuators and hull: what the vehicle can still do
  - {t: 6, duration: 6, vehicle: lauv_1, kind: fin_stuck, fin: 0}
  - {t: 8, duration: 6, vehicle: lauv_1, kind: fin_range, fin: 1, max_angle_deg: 4}
  - {t: 20, duration: 6, vehicle: lauv_1, kind: fin_slow, fin: 3, max_rate_deg_s: 10}
  - {t: 12, duration: 4, vehicle: lauv_1, kind: thruster_efficiency, efficiency: 0.6}
  - {t: 17, duration: 2, vehicle: lauv_1, kind: thruster_stuck}
  - {t: 26, duration: 2, vehicle: lauv_1, kind: thruster_lost}
  - {t: 24, duration: 6, vehicle: lauv_1, kind: leak, leak_rate: 0.5}
