# dive-turn-surface: the default mission of lauvsim-autopilot (about a minute).
#
# Dive to 5 m at 1.5 m/s, hold the depth, turn 90 degrees to starboard (east)
# and hold again, then come back to the surface. The autopilot steers from the
# simulated sensors only; the summary scores the depth and heading errors of
# the phases marked score: true, after settle_time seconds of each.
#
# Format (docs/autopilot.md): every key below is known, unknown keys are
# rejected; phases run in order, each until its end condition:
#   until: time             after duration s (the default)
#   until: depth_reached    |depth - depth| < depth_tolerance, else fails after timeout s
#   until: heading_reached  |heading error| < heading_tolerance_deg, else fails after timeout s
#   until: surfaced         measured depth < surface_depth: ends the mission (last phase only)

name: dive-turn-surface
settle_time: 8.0              # s of a scored phase not counted (the transient)
depth_tolerance: 0.3          # m, for until: depth_reached
heading_tolerance_deg: 5.0    # deg, for until: heading_reached
surface_depth: 0.3            # m, for until: surfaced
controller: lauv-controller.yaml   # gains and plant numbers, beside this file
                              # (lauvsim-autopilot --controller FILE wins over it)

phases:
  - name: dive                # nose down to 5 m, heading north
    speed: 1.5                # m/s through the water
    depth: 5.0                # m, positive down
    heading_deg: 0.0          # deg, 0 north, 90 east
    until: depth_reached
    timeout: 40.0             # s: not at depth by then is a failure
  - name: hold                # level flight at depth
    speed: 1.5
    depth: 5.0
    heading_deg: 0.0
    duration: 15.0            # s
    score: true
  - name: turn                # 90 degrees to starboard at depth
    speed: 1.5
    depth: 5.0
    heading_deg: 90.0
    until: heading_reached
    timeout: 30.0
  - name: hold-east           # hold depth and the new heading
    speed: 1.5
    depth: 5.0
    heading_deg: 90.0
    duration: 15.0
    score: true
  - name: surface             # climb back; the mission ends at the surface
    speed: 1.5
    depth: 0.0
    heading_deg: 90.0
    until: surfaced
    timeout: 40.0
