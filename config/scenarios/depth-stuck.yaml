# Fault injection (docs/faults.md): the pressure sensor freezes 8 s into the
# dive, before the autopilot reaches 5 m, and recovers 10 s later: the
# autopilot believes it is still shallow and keeps diving.
#   MODE=lockstep SCENARIO=config/scenarios/depth-stuck.yaml scripts/run-mission
faults:
  - {t: 8, duration: 10, vehicle: lauv_1, kind: stuck, device: depth}
