"""Prints the timing figures of a lauvsimd JSON summary (--json-summary): the
lines docs/deployment.md quotes for a run under systemd and one without it.
  print_figures.py SUMMARY.json [LABEL]
Exit 1 if the summary lacks them."""
import json
import sys

label = sys.argv[2] if len(sys.argv) > 2 else sys.argv[1]
try:
    with open(sys.argv[1]) as f:
        s = json.load(f)
except (OSError, ValueError) as e:
    print(f"{label}: cannot read the summary: {e}")
    sys.exit(1)
t = s.get("telemetry") or {}
w = t.get("wakeup_us") or {}
e = t.get("exec_us") or {}
rt = s.get("realtime") or {}
if not w:
    print(f"{label}: no wake-up figures in the summary")
    sys.exit(1)
print(f"{label}: {s['ticks']} ticks, policy {rt.get('policy')} {rt.get('priority')}, "
      f"memory locked {rt.get('memory_locked')}, degraded {rt.get('degraded')}")
print(f"  wake-up latency us: p50 {w['p50']:.1f} p99 {w['p99']:.1f} p99.9 {w['p999']:.1f} "
      f"max {w['max']:.1f}")
print(f"  execution per tick us: p50 {e.get('p50', 0):.1f} p99 {e.get('p99', 0):.1f} "
      f"max {e.get('max', 0):.1f}")
print(f"  loop CPU load: mean {t['cpu_load_pct']:.2f}% max {t['max_cpu_load_pct']:.2f}%; "
      f"deadline misses {t['deadline_misses']}, overruns {t['overruns']}")
