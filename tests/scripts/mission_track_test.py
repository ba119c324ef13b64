#!/usr/bin/python3
"""scripts/mission_track.py's heading: no 0/360 jump when the vehicle points
north and yaws either way, and a full turn reads 360, not 0."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
from mission_track import unwrapped_degrees  # noqa: E402


def check(name, got, expected):
    if any(abs(g - e) > 1e-9 for g, e in zip(got, expected)) or len(got) != len(expected):
        print(f"FAIL {name}: got {got}, expected {expected}")
        return False
    return True


ok = True
# North, yawing a degree either way: psi wraps from 0.01 rad to 2*pi - 0.01.
north = [0.0, math.radians(1), math.radians(-1) + 2 * math.pi, math.radians(2)]
ok &= check("north", unwrapped_degrees(north), [0.0, 1.0, -1.0, 2.0])
# A full turn to starboard in 90 degree steps ends at 360.
turn = [math.radians(d % 360) for d in (0, 90, 180, 270, 360)]
ok &= check("full turn", unwrapped_degrees(turn), [0.0, 90.0, 180.0, 270.0, 360.0])
# The first heading is put in [-180, 180).
ok &= check("start", unwrapped_degrees([math.radians(350)]), [-10.0])
sys.exit(0 if ok else 1)
