#!/usr/bin/env bash
# The bridge's unit as shipped: `systemd-analyze verify` has no complaint
# about it, `security --offline` scores <= 1.5, it is the supervisor the
# bridge needs (always restarted, never giving up, not bound to the daemon,
# no real time), it runs as the daemon's user, it names the installed profile,
# and every system call the bridge makes in service (strace through start,
# both domains, SIGTERM) is allowed by its SystemCallFilter=.
#   check_bridge_unit.sh UNIT BRIDGE_BINARY DAEMON_UNIT SOURCE_DIR
# Exit 77 (skip) only without systemd-analyze or strace.
set -euo pipefail
unit=$1 binary=$2 daemon_unit=$3 source=$4
max_exposure=1.5
for t in systemd-analyze strace; do
  command -v $t >/dev/null || { echo "SKIP: $t not found (scripts/install-deps)"; exit 77; }
done
strace -f -o /dev/null true 2>/dev/null || { echo "SKIP: strace cannot trace here (ptrace refused)"; exit 77; }
fail=0
bad() { echo "FAIL: $*"; fail=1; }
source "$(dirname "$0")/unit_checks.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

exec_start='ExecStart=/usr/bin/lauvsim-bridge --config /etc/lauvsim/bridge/shore-link.yaml'
grep -qx "$exec_start" "$unit" || bad "ExecStart= is not '$exec_start'"
# The profile it names is the one config/CMakeLists.txt installs there.
[[ -f $source/config/bridge/shore-link.yaml ]] || bad "config/bridge/shore-link.yaml is missing"
sed "s|^ExecStart=/usr/bin/lauvsim-bridge |ExecStart=$binary |" "$unit" >"$tmp/lauvsim-bridge.service"
verify_unit "$tmp/lauvsim-bridge.service" lauvsim-bridge
security_at_most "$unit" "$max_exposure"

echo "== supervision and identity"
[[ $(unit_value Restart "$unit") == always ]] || bad "not Restart=always: a lost link must not end it"
[[ $(unit_value StartLimitIntervalSec "$unit") == 0 ]] || bad "StartLimitIntervalSec is not 0: it would give up"
for k in Requires BindsTo PartOf; do
  [[ -z $(unit_value $k "$unit") ]] || bad "$k= ties it to another unit's restarts"
done
[[ $(unit_value RestrictRealtime "$unit") == yes ]] || bad "RestrictRealtime= is not yes: it needs no real time"
[[ $(unit_value User "$unit") == "$(unit_value User "$daemon_unit")" ]] || bad "User= differs from lauvsimd's"
# The shore side talks over the radio link: the daemon's IPAddressDeny=any
# would cut it off.
[[ -z $(unit_value IPAddressDeny "$unit") ]] || bad "IPAddressDeny= is set: the bridge must reach the shore"

echo "== system calls in service"
allowed_syscalls "$unit" "$tmp/allowed"
strace -f -qq -o "$tmp/strace" "$binary" --config "$source/config/bridge/shore-link.yaml" \
  --vehicle-domain 203 --shore-domain 204 --report-period 1 >"$tmp/bridge.log" 2>&1 &
tracer=$!
# In service: it has sent at least one report period (both domains up,
# samples forwarded if any), then a second for good measure.
for _ in $(seq 300); do
  grep -q 'B/s payload' "$tmp/bridge.log" 2>/dev/null && break
  sleep 0.1
done
grep -q 'B/s payload' "$tmp/bridge.log" || bad "the bridge logged no report within 30 s"
sleep 1
bridge=$(pgrep -P "$tracer" || true)
if [[ -n $bridge ]]; then
  kill -TERM "$bridge"
else
  bad "no bridge process under strace"
  kill -TERM "$tracer" 2>/dev/null || true
fi
set +e
wait "$tracer"
rc=$?
set -e
[[ $rc -eq 0 ]] || { cat "$tmp/bridge.log"; bad "lauvsim-bridge under strace exited $rc"; }
used_within "$tmp/strace" "$tmp/allowed" lauvsim-bridge
exit $fail
