#!/usr/bin/env bash
# The unit gives lauvsimd no capabilities (CapabilityBoundingSet= empty) and
# relies on LimitRTPRIO=90 and LimitMEMLOCK=infinity instead. This runs the
# daemon the way the unit does -- an unprivileged user, empty bounding set,
# no new privileges, those rlimits, also inside a user namespace like
# PrivateUsers=yes -- with loop.realtime: required, so it exits 69 unless it
# gets SCHED_FIFO 80 and mlockall. The controls take each rlimit away and
# expect the refusal, so the check can fail.
#   check_unprivileged_realtime.sh LAUVSIMD_BINARY CONFIG_DIR
# Skipped (77) when not root (it has to set rlimits and switch users), when
# this machine refuses SCHED_FIFO even to root, or when the hard rlimits are
# below the unit's and cannot be raised (a container without
# CAP_SYS_RESOURCE): then only the mlockall refusal is checked.
set -euo pipefail
binary=$1 config_dir=$2
if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: needs root to raise rlimits and switch to an unprivileged user"
  exit 77
fi
for t in setpriv prlimit chrt; do
  command -v $t >/dev/null || { echo "SKIP: $t not found (util-linux)"; exit 77; }
done
chrt -f 80 true 2>/dev/null || { echo "SKIP: this machine refuses SCHED_FIFO even to root"; exit 77; }
fail=0
bad() { echo "FAIL: $*"; fail=1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
chmod 0755 "$tmp"
mkdir -m 1777 "$tmp/out"
cp "$binary" "$tmp/lauvsimd"
cp -r "$config_dir/vehicles" "$config_dir/devices" "$tmp/"
sed 's/^\( *realtime:\) *degrade/\1 required/' "$config_dir/lauvsimd.yaml" >"$tmp/lauvsimd.yaml"
grep -q '^ *realtime: required' "$tmp/lauvsimd.yaml" || { echo "FAIL: cannot set loop.realtime: required"; exit 1; }
chmod -R a+rX "$tmp"

nobody=65534
drop=(setpriv --reuid=$nobody --regid=$nobody --clear-groups --inh-caps=-all --bounding-set=-all
  --no-new-privs --)
daemon=("$tmp/lauvsimd" --config "$tmp/lauvsimd.yaml" --duration 0.5 --domain 201)  # its own DDS domain

# run NAME EXPECTED_EXIT PRLIMIT_OPTIONS... -- [WRAPPER...]
run() {
  local name=$1 want=$2
  shift 2
  local limits=()
  while [[ $1 != -- ]]; do limits+=("$1"); shift; done
  shift
  local summary=$tmp/out/$name.json rc
  set +e
  prlimit "${limits[@]}" -- "${drop[@]}" "$@" "${daemon[@]}" --json-summary "$summary" \
    >"$tmp/$name.log" 2>&1
  rc=$?
  set -e
  echo "== $name: exit $rc (want $want)"
  grep -E 'loop thread:|memory:|refused|critical' "$tmp/$name.log" || true
  [[ $rc -eq $want ]] || { cat "$tmp/$name.log"; bad "$name exited $rc, want $want"; return; }
  if [[ $want -eq 0 ]]; then
    grep -q '"policy": "fifo"' "$summary" || bad "$name: the loop thread is not SCHED_FIFO"
    grep -q '"priority": 80' "$summary" || bad "$name: the loop priority is not 80"
    grep -q '"memory_locked": true' "$summary" || bad "$name: memory is not locked"
  fi
}

if ! prlimit --rtprio=90:90 --memlock=unlimited:unlimited true 2>/dev/null; then
  echo "cannot raise the hard rlimits to LimitRTPRIO=90 / LimitMEMLOCK=infinity here (no"
  echo "CAP_SYS_RESOURCE); this process has RTPRIO $(ulimit -Hr) and MEMLOCK $(ulimit -Hl) KiB."
  memlock=$(ulimit -Hl)
  if [[ $memlock != unlimited ]] && ((memlock < 65536)); then
    run no-memlock 69 --memlock=$((memlock * 1024)) --
    grep -q 'mlockall' "$tmp/no-memlock.log" || bad "no-memlock: the refusal does not name mlockall"
  fi
  ((fail == 0)) || exit 1
  echo "SKIP: the unit's limits cannot be reproduced here; SCHED_FIFO without capabilities not checked"
  exit 77
fi
run unit-limits 0 --rtprio=90 --memlock=unlimited --
if unshare --user --map-current-user true 2>/dev/null; then
  run unit-limits-userns 0 --rtprio=90 --memlock=unlimited -- unshare --user --map-current-user
else
  echo "== unit-limits-userns: not run (no unprivileged user namespaces here)"
fi
run no-rtprio 69 --rtprio=0 --memlock=unlimited --
grep -q 'RLIMIT_RTPRIO' "$tmp/no-rtprio.log" || bad "no-rtprio: the refusal does not name RLIMIT_RTPRIO"
run rtprio-below-priority 69 --rtprio=79 --memlock=unlimited --
run no-memlock 69 --rtprio=90 --memlock=65536 --
grep -q 'mlockall' "$tmp/no-memlock.log" || bad "no-memlock: the refusal does not name mlockall"
exit $fail
