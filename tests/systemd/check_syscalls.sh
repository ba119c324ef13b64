#!/usr/bin/env bash
# Every system call lauvsimd makes is allowed by the unit's SystemCallFilter=
# (@system-service without @privileged and @obsolete, as systemd-analyze
# syscall-filter expands them). PID 1 here is not systemd, so instead of
# running the unit this traces the daemon with strace through what it does
# in service: real-time start (SCHED_FIFO pinned to CPU 0, mlockall, heap
# reserve), READY=1,
# STATUS= and WATCHDOG=1 to a notify socket, the journal sink, trace and JSON
# summary files, SIGUSR1, SIGUSR2 hold and release, SIGTERM.
#   check_syscalls.sh UNIT LAUVSIMD_BINARY CONFIG_YAML
# Skipped (77) without systemd-analyze, strace (or ptrace), or python3.
set -euo pipefail
unit=$1 binary=$2 config=$3
for t in systemd-analyze strace python3; do
  command -v $t >/dev/null || { echo "SKIP: $t not found"; exit 77; }
done
strace -f -o /dev/null true 2>/dev/null || { echo "SKIP: strace cannot trace here (ptrace refused)"; exit 77; }
tmp=$(mktemp -d)
listener=
cleanup() { [[ -n $listener ]] && kill "$listener" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT

fail=0
bad() { echo "FAIL: $*"; fail=1; }
source "$(dirname "$0")/unit_checks.sh"
allowed_syscalls "$unit" "$tmp/allowed"
((fail == 0)) || exit 1

# A notify socket that only listens, so READY/STATUS/WATCHDOG take their
# real path.
python3 - "$tmp/notify" <<'PY' &
import socket, sys
s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
s.bind(sys.argv[1])
while True:
    s.recv(4096)
PY
listener=$!
for _ in $(seq 50); do [[ -S $tmp/notify ]] && break; sleep 0.1; done

# The configuration with the loop pinned, so sched_setaffinity is traced too.
cp -r "$(dirname "$config")/vehicles" "$(dirname "$config")/devices" "$tmp/"
sed 's/^\( *\)# cpus: \[1\]/\1cpus: [0]/' "$config" >"$tmp/lauvsimd.yaml"
grep -q '^ *cpus: \[0\]' "$tmp/lauvsimd.yaml" || { echo "FAIL: cannot pin the loop in a copy of $config"; exit 1; }

NOTIFY_SOCKET=$tmp/notify WATCHDOG_USEC=400000 JOURNAL_STREAM=0:0 \
  strace -f -qq -o "$tmp/strace" "$binary" --config "$tmp/lauvsimd.yaml" --duration 0 --domain 202 \
  --trace "$tmp/trace.csv" --json-summary "$tmp/summary.json" >"$tmp/daemon.log" 2>&1 &
tracer=$!
daemon=
for _ in $(seq 300); do
  daemon=$(pgrep -P "$tracer" || true)
  [[ -n $daemon ]] && grep -q 'READY=1' "$tmp/strace" 2>/dev/null && break
  sleep 0.1
done
[[ -n $daemon ]] || { echo "FAIL: lauvsimd did not start"; exit 1; }
sleep 1.5
kill -USR1 "$daemon"; sleep 0.5
kill -USR2 "$daemon"; sleep 1.0
kill -USR2 "$daemon"; sleep 0.5
kill -TERM "$daemon"
set +e
wait "$tracer"
rc=$?
set -e
echo "lauvsimd under strace exited $rc"
[[ $rc -eq 0 ]] || { cat "$tmp/daemon.log"; echo "FAIL: lauvsimd exited $rc"; exit 1; }

# execve runs before the filter is in place for the first one; it is in
# @system-service anyway and listed like the rest.
used_within "$tmp/strace" "$tmp/allowed" lauvsimd
exit $fail
