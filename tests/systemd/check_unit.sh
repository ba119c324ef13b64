#!/usr/bin/env bash
# The unit as shipped passes `systemd-analyze verify` without a single
# complaint about it, scores <= 2.0 in `systemd-analyze security --offline`,
# and agrees with the daemon's default configuration (real time, and DDS on
# loopback only, which its IP filter allows and nothing else).
#   check_unit.sh UNIT LAUVSIMD_BINARY CONFIG_YAML [SECURITY_DROP_IN]
# With the DDS Security drop-in (systemd/lauvsimd-security.conf), the unit
# with it applied verifies as cleanly and scores <= 1.5.
# verify needs ExecStart= to exist, so it checks a copy whose ExecStart= names
# the built binary; User= is not resolved by verify (systemd 252), the user is
# checked by check_sysusers.sh. Exit 77 (skip) only without systemd-analyze.
set -euo pipefail
unit=$1 binary=$2 config=$3 dropin=${4:-}
max_exposure=2.0
max_exposure_with_credentials=1.5

if ! command -v systemd-analyze >/dev/null; then
  echo "SKIP: systemd-analyze not found (Debian package 'systemd', scripts/install-deps)"
  exit 77
fi
fail=0
bad() { echo "FAIL: $*"; fail=1; }
source "$(dirname "$0")/unit_checks.sh"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Same file name: the unit name is lauvsimd.service.
grep -q '^ExecStart=/usr/sbin/lauvsimd ' "$unit" || bad "ExecStart= does not start /usr/sbin/lauvsimd"
sed "s|^ExecStart=/usr/sbin/lauvsimd |ExecStart=$binary |" "$unit" >"$tmp/lauvsimd.service"

verify_unit "$tmp/lauvsimd.service" lauvsimd
security_at_most "$unit" "$max_exposure"

if [[ -n $dropin ]]; then
  # A drop-in's lines after the unit's, in one file: what systemd merges.
  mkdir -p "$tmp/with-credentials"
  cat "$unit" "$dropin" >"$tmp/with-credentials/lauvsimd.service"
  grep -q -- '--security %d' "$dropin" || bad "the drop-in does not pass the credentials directory"
  sed "s|^ExecStart=/usr/sbin/lauvsimd |ExecStart=$binary |" "$tmp/with-credentials/lauvsimd.service" \
    >"$tmp/lauvsimd.service"
  verify_unit "$tmp/lauvsimd.service" lauvsimd
  security_at_most "$tmp/with-credentials/lauvsimd.service" "$max_exposure_with_credentials"
fi

echo "== the unit and config/lauvsimd.yaml agree"
priority=$(sed -n 's/^ *priority: *\([0-9]*\).*/\1/p' "$config" | head -n1)
rtprio=$(unit_value LimitRTPRIO "$unit")
[[ -n $priority && -n $rtprio ]] || bad "cannot read loop.priority ($priority) or LimitRTPRIO ($rtprio)"
if [[ -n $priority && -n $rtprio ]] && ((rtprio < priority)); then
  bad "LimitRTPRIO=$rtprio is below loop.priority $priority: SCHED_FIFO would be refused"
fi
[[ $(unit_value LimitMEMLOCK "$unit") == infinity ]] || bad "LimitMEMLOCK is not infinity: mlockall(MCL_FUTURE) would fail"
# The loop thread alone is raised by the daemon; a unit-wide policy would
# make every thread FIFO, and RestrictRealtime=yes would refuse the loop.
[[ -z $(unit_value CPUSchedulingPolicy "$unit") ]] || bad "CPUSchedulingPolicy= is set for the whole service"
[[ $(unit_value RestrictRealtime "$unit") == no ]] || bad "RestrictRealtime= is not 'no'"
[[ $(unit_value Type "$unit") == notify && $(unit_value NotifyAccess "$unit") == main ]] || bad "not Type=notify with NotifyAccess=main"
[[ -n $(unit_value WatchdogSec "$unit") ]] || bad "no WatchdogSec="
families=$(unit_value RestrictAddressFamilies "$unit")
for f in AF_UNIX AF_INET AF_INET6 AF_NETLINK; do
  [[ " $families " == *" $f "* ]] || bad "RestrictAddressFamilies= lacks $f (DDS, sd_notify, journal)"
done
# The daemon stays on the vehicle's computer: DDS over loopback only. Cyclone
# listens on 0.0.0.0 whatever its profile says, so the unit closes every
# other address; that holds only while the configuration's DDS is loopback.
[[ $(unit_value IPAddressDeny "$unit") == any ]] || bad "not IPAddressDeny=any: Cyclone's ports would be open on every interface"
[[ $(unit_value IPAddressAllow "$unit") == localhost ]] || bad "IPAddressAllow= is not 'localhost'"
profile=$(sed -n 's/^ *profile: *\([^ #]*\).*/\1/p' "$config" | head -n1)
if [[ -z $profile ]]; then
  echo "config/lauvsimd.yaml: the built-in DDS profile (interface lo, peer 127.0.0.1)"
else
  xml=$(dirname "$config")/$profile
  if [[ ! -f $xml ]]; then
    bad "dds.profile $profile: no such file"
  else
    grep -q '<NetworkInterface name="lo"/>' "$xml" || bad "$profile is not on the loopback interface: IPAddressDeny=any would cut it off"
    if grep -o '<Peer address="[^"]*"' "$xml" | grep -qv '"127\.0\.0\.1"'; then
      bad "$profile has a peer other than 127.0.0.1: IPAddressDeny=any would cut it off"
    fi
  fi
fi

exit $fail
