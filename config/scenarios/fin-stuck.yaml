# Fault injection (docs/faults.md): the starboard fin (1) jams at +6° (nose
# down) 25 s into the mission, while the autopilot holds 5 m, and is freed
# 20 s later. For a controller run: no commands, only the fault.
#   MODE=lockstep SCENARIO=config/scenarios/fin-stuck.yaml scripts/run-mission
faults:
  - {t: 25, duration: 20, vehicle: lauv_1, kind: fin_stuck, fin: 1, angle_deg: 6}
