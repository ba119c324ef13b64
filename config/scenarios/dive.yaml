# A short open-loop mission for lauv_1 (no controller): accelerate at the
# surface, dive on the elevator, level off, climb back. Times are sim time, s.
# Fins: 0 top, 1 starboard, 2 bottom, 3 port; positive on the horizontal pair
# (1 and 3) pitches the nose down.
commands:
  - {t: 0.0, vehicle: lauv_1, thruster: 0.77}                # ~8.5 N: cruise at ~1.4 m/s
  - {t: 5.0, vehicle: lauv_1, fins_deg: [0, 8, 0, 8]}        # dive
  - {t: 15.0, vehicle: lauv_1, fins_deg: [0, 0, 0, 0]}       # level the fins
  - {t: 20.0, vehicle: lauv_1, fins_deg: [0, -8, 0, -8]}     # climb
  - {t: 28.0, vehicle: lauv_1, fins_deg: [0, 0, 0, 0]}
  - {t: 30.0, vehicle: lauv_1, thruster: 0.0}                # stop and float up
