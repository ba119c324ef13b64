#!/usr/bin/env bash
# The container tests of the packages under a real systemd (docs/deployment.md,
# "Tested under a real systemd"). One check per call, each a ctest test:
#   check.sh boot STATE DEBS UPGRADE_DEBS PROBE   build/boot the container
#   check.sh NAME STATE                           one check inside it
#   check.sh shutdown STATE                       power it off, delete the copy
# STATE is the folder the calls share (the container's PID). Exit 0 pass,
# 1 fail, 77 skipped (the reason on stdout: the machine cannot boot a
# container). The checks run in the order tests/system/CMakeLists.txt gives;
# each leaves the service as the next one expects it.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=container.sh
source "$here/container.sh"

name=$1
LAUV_STATE=$2
shift 2
mkdir -p "$LAUV_STATE"
fail=0
bad() {
  echo "FAIL: $*"
  fail=1
}
ic() { in_container "$@"; }
prop() { ic systemctl show -P "$2" "$1"; }
main_pid() { prop lauvsimd.service MainPID; }
# Waits up to $2 s for `systemctl is-active $1` to say $3.
wait_state() {
  local unit=$1 seconds=$2 want=$3 i
  for ((i = 0; i < seconds * 10; i++)); do
    [[ $(ic systemctl is-active "$unit" || true) == "$want" ]] && return 0
    sleep 0.1
  done
  return 1
}
# The unit's last N journal lines (systemd's and the daemon's), as text. A
# variable, not a pipe into grep -q: with pipefail, grep's early exit would
# fail the pipe.
unit_log() { ic journalctl --no-pager -o cat -u "$1" -n "$2"; }

if [[ $name != boot && -f $LAUV_STATE/skip ]]; then
  echo "skipped: $(cat "$LAUV_STATE/skip")"
  exit 77
fi

case $name in
boot)
  debs=$1 upgrade=$2 probe=$3
  reason=$(container_unavailable)
  if [[ -n $reason ]]; then
    echo "$reason" >"$LAUV_STATE/skip"
    echo "skipped: $reason"
    exit 77
  fi
  rm -f "$LAUV_STATE/skip"
  shutdown_container "$LAUV_STATE"  # a copy left by an interrupted run
  # Without the Debian archive the tree cannot be made: a machine that cannot
  # boot a container, said as such (the logs are printed above).
  for step in ensure_base_tree "ensure_dependencies $debs/*.deb"; do
    if ! $step; then
      reason="cannot prepare the container tree ($step failed: no Debian archive?)"
      echo "$reason" >"$LAUV_STATE/skip"
      echo "skipped: $reason"
      exit 77
    fi
  done
  boot_container "$LAUV_STATE" --bind-ro="$debs:/debs" --bind-ro="$upgrade:/debs-upgrade" \
    --bind-ro="$(dirname "$probe"):/probe"
  ;;

shutdown)
  shutdown_container "$LAUV_STATE"
  ;;

# apt installs the three packages; the postinst made the user, enabled and
# started lauvsimd; the bridge is installed but not enabled.
install)
  # the globs are the container's: its /debs is bound from the host
  ic env DEBIAN_FRONTEND=noninteractive sh -c \
    'apt-get install -y -q --no-install-recommends /debs/lauvsim_*.deb /debs/lauvsim-tools_*.deb /debs/lauvsim-shore_*.deb'
  for p in lauvsim lauvsim-tools lauvsim-shore; do
    s=$(ic dpkg-query -W -f='${db:Status-Status} ${Version}' "$p" || true)
    echo "$p: $s"
    [[ $s == installed* ]] || bad "$p is not installed"
  done
  user=$(ic getent passwd lauvsim || true)
  echo "user: $user"
  [[ $user == lauvsim:x:*:*:*:/var/lib/lauvsim:/usr/sbin/nologin ]] || bad "no system user lauvsim"
  [[ $(ic systemctl is-enabled lauvsimd || true) == enabled ]] || bad "lauvsimd.service is not enabled"
  [[ $(ic systemctl is-enabled lauvsim-bridge || true) == disabled ]] ||
    bad "lauvsim-bridge.service should be installed disabled"
  wait_state lauvsimd 15 active || bad "lauvsimd is not active after the install"
  ;;

# Type=notify: active only after READY=1. With a drop-in that makes the
# daemon send it 3 s late (a shell that sleeps, then execs lauvsimd under the
# same main PID), the unit stays "activating" for those 3 s, and
# `systemctl start` returns only when it is active.
ready_after_notify)
  d=/run/systemd/system/lauvsimd.service.d
  ic mkdir -p $d
  # the unit's own command line; inside the quoted sh -c argument systemd
  # substitutes ${VAR}, not $VAR
  exec_start=$(prop lauvsimd ExecStart | sed -E 's/.*argv\[\]=([^;]*) ;.*/\1/; s/\$LAUVSIMD_OPTS/${LAUVSIMD_OPTS}/')
  printf '[Service]\nExecStart=\nExecStart=/bin/sh -c "sleep 3; exec %s"\n' "$exec_start" |
    ic tee $d/zz-test-late-ready.conf >/dev/null
  ic systemctl daemon-reload
  ic systemctl stop lauvsimd
  t0=$(date +%s.%N)
  ic systemctl start --no-block lauvsimd
  sleep 1.5
  during=$(prop lauvsimd ActiveState)
  ic systemctl start lauvsimd  # waits for the start job
  t1=$(date +%s.%N)
  after=$(prop lauvsimd ActiveState)
  waited=$(/usr/bin/python3 -c "print(f'{$t1 - $t0:.1f}')")
  echo "READY=1 3 s late: $during at 1.5 s, $after after $waited s"
  [[ $during == activating ]] || bad "the unit was $during before READY=1, want activating"
  [[ $after == active ]] || bad "the unit was $after after READY=1, want active"
  /usr/bin/python3 -c "import sys; sys.exit(0 if $t1 - $t0 >= 3 else 1)" ||
    bad "systemctl start returned after $waited s, before READY=1"
  ic rm -f $d/zz-test-late-ready.conf
  ic systemctl daemon-reload
  ic systemctl restart lauvsimd
  [[ $(prop lauvsimd ActiveState) == active ]] || bad "not active again after the drop-in went"
  log=$(unit_log lauvsimd 200)
  grep -q "Started lauvsimd.service" <<<"$log" || bad "no 'Started' line in the journal"
  ;;

# STATUS= reaches systemctl status (the telemetry line, every second).
status_line)
  sleep 2.5
  status=$(ic systemctl status lauvsimd --no-pager || true)
  sed -n 1,12p <<<"$status"
  text=$(prop lauvsimd StatusText)
  echo "StatusText: $text"
  [[ -n $text ]] || bad "no STATUS= text"
  grep -q 'Status: "' <<<"$status" || bad "systemctl status shows no Status: line"
  ;;

# The loop held (SIGUSR2) past WatchdogSec: systemd kills it (SIGABRT),
# Restart=on-failure brings it back (NRestarts + 1) and it flies again.
watchdog_restart)
  pid0=$(main_pid)
  n0=$(prop lauvsimd NRestarts)
  ic systemctl kill --kill-whom=main -s SIGUSR2 lauvsimd
  ok=0
  for ((i = 0; i < 200; i++)); do
    if [[ $(prop lauvsimd NRestarts) -gt $n0 && $(prop lauvsimd ActiveState) == active ]]; then
      ok=1
      break
    fi
    sleep 0.1
  done
  pid1=$(main_pid)
  echo "NRestarts $n0 -> $(prop lauvsimd NRestarts), MainPID $pid0 -> $pid1"
  ((ok)) || bad "not restarted within 20 s of the loop being held"
  [[ $pid1 != "$pid0" ]] || bad "the same process still runs"
  log=$(unit_log lauvsimd 100)
  grep -i "watchdog" <<<"$log" || true
  grep -qi "watchdog timeout" <<<"$log" || bad "systemd did not log a watchdog timeout"
  sleep 2
  t1=$(prop lauvsimd StatusText)
  sleep 1.5
  t2=$(prop lauvsimd StatusText)
  echo "after the restart: $t2"
  [[ -n $t2 && $t1 != "$t2" ]] || bad "the restarted daemon's status does not advance"
  ;;

# The journal has the daemon's lines with their priorities: its warning (the
# SIGUSR2 hold of the previous invocation) at 4, its ready line at 6.
journal_priorities)
  ic journalctl --no-pager -o json -u lauvsimd SYSLOG_IDENTIFIER=lauvsimd -n 500 >"$LAUV_STATE/journal.json"
  /usr/bin/python3 - "$LAUV_STATE/journal.json" <<'PY' || fail=1
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
def prio(pattern):
    return sorted({l.get("PRIORITY") for l in lines if pattern in str(l.get("MESSAGE", ""))})
ok = True
for pattern, want in [("ready: world with", "6"), ("SIGUSR2 fault injection", "4")]:
    got = prio(pattern)
    print(f"'{pattern}': PRIORITY {got}, want {want}")
    if got != [want]:
        print(f"FAIL: '{pattern}' is not logged at priority {want}")
        ok = False
sys.exit(0 if ok else 1)
PY
  ;;

# The sandbox in force on the running daemon: as its user, in its mount
# namespace, only its StateDirectory, LogsDirectory and private /tmp, /var/tmp
# can be written.
sandbox_writes)
  pid=$(main_pid)
  uid=$(ic id -u lauvsim)
  gid=$(ic id -g lauvsim)
  writable=$(ic nsenter -t "$pid" -m -S "$uid" -G "$gid" -- \
    find / \( -path /proc -o -path /sys \) -prune -o -type d -writable -print 2>/dev/null || true)
  echo "writable directories for lauvsimd:"
  echo "$writable" | sed 's/^/  /'
  while read -r d; do
    case $d in
    /var/lib/lauvsim | /var/lib/lauvsim/* | /var/log/lauvsim | /var/log/lauvsim/* | /tmp | /tmp/* | /var/tmp | /var/tmp/*) ;;
    "") ;;
    *) bad "lauvsimd can write to $d" ;;
    esac
  done <<<"$writable"
  for d in /var/lib/lauvsim /var/log/lauvsim; do
    grep -qx "$d" <<<"$writable" || bad "lauvsimd cannot write to its own $d"
  done
  for d in /run /run/lock /dev/shm /etc /var/lib; do
    if ic nsenter -t "$pid" -m -S "$uid" -G "$gid" -- touch "$d/.lauvsim-probe" 2>/dev/null; then
      bad "created a file in $d"
    fi
  done
  ;;

# No capabilities in any set, no new privileges, a seccomp filter, on the
# running daemon's every thread.
capabilities)
  pid=$(main_pid)
  for task in $(ic ls /proc/"$pid"/task); do
    st=$(ic cat /proc/"$pid"/task/"$task"/status)
    comm=$(ic cat /proc/"$pid"/task/"$task"/comm)
    for f in CapInh CapPrm CapEff CapBnd CapAmb; do
      v=$(awk -v f="$f:" '$1 == f {print $2}' <<<"$st")
      [[ $v == 0000000000000000 ]] || bad "thread $comm: $f is $v"
    done
    [[ $(awk '$1 == "NoNewPrivs:" {print $2}' <<<"$st") == 1 ]] || bad "thread $comm: NoNewPrivs is not 1"
    [[ $(awk '$1 == "Seccomp:" {print $2}' <<<"$st") == 2 ]] || bad "thread $comm: no seccomp filter"
  done
  echo "$(ic ls /proc/"$pid"/task | wc -w) threads: no capabilities, NoNewPrivs 1, Seccomp 2"
  ;;

# The system-call filter refuses what it must: the probe under the installed
# unit's own sandbox (a copy of lauvsimd.service running the probe instead)
# gets EPERM from ptrace, which the same probe outside it may call.
syscall_filter)
  ic cp /usr/lib/systemd/system/lauvsimd.service /run/systemd/system/lauvsim-probe.service
  ic mkdir -p /run/systemd/system/lauvsim-probe.service.d
  printf '[Service]\nType=oneshot\nExecStart=\nExecStart=/probe/syscall_probe\nWatchdogSec=0\nRestart=no\nStandardOutput=journal\n' |
    ic tee /run/systemd/system/lauvsim-probe.service.d/probe.conf >/dev/null
  ic systemctl daemon-reload
  ic systemctl start lauvsim-probe
  inside=$(ic journalctl --no-pager -o cat -u lauvsim-probe _COMM=syscall_probe -n 5)
  outside=$(ic setpriv --reuid=lauvsim --regid=lauvsim --clear-groups /probe/syscall_probe)
  echo "under the unit: $(tr '\n' ' ' <<<"$inside")"
  echo "outside it:     $(tr '\n' ' ' <<<"$outside")"
  grep -qx "ptrace: EPERM" <<<"$inside" || bad "ptrace was not refused with EPERM under the unit"
  grep -qx "getpid: ok" <<<"$inside" || bad "the probe did not run under the unit"
  grep -qx "ptrace: ok" <<<"$outside" || bad "ptrace fails outside the unit too: the probe proves nothing"
  ic rm -rf /run/systemd/system/lauvsim-probe.service /run/systemd/system/lauvsim-probe.service.d
  ic systemctl daemon-reload
  ;;

# SCHED_FIFO and locked memory through the unit's LimitRTPRIO=/LimitMEMLOCK=
# alone (the user has no capabilities), where the container lets them
# through. Where it does not (its PID 1's hard limits are lower and it has no
# CAP_SYS_RESOURCE to raise them, because the host's root lacks it too), the
# daemon runs degraded and names the hard limit as the cap.
realtime_limits)
  pid=$(main_pid)
  limits=$(ic cat /proc/"$pid"/limits)
  pid1=$(ic cat /proc/1/limits)
  grep -E "Max realtime priority|Max locked memory" <<<"$limits"
  rtprio_hard=$(awk '/^Max realtime priority/ {print $5}' <<<"$pid1")
  memlock_hard=$(awk '/^Max locked memory/ {print $5}' <<<"$pid1")
  echo "the container's PID 1 has the hard limits RTPRIO $rtprio_hard, MEMLOCK $memlock_hard"
  vmlck=$(ic awk '$1 == "VmLck:" {print $2}' /proc/"$pid"/status)
  fifo=""
  for task in $(ic ls /proc/"$pid"/task); do
    # stat fields 40 and 41 (counted after the parenthesised name): rt_priority, policy
    read -r rtprio policy < <(ic cat /proc/"$pid"/task/"$task"/stat | sed 's/.*) //' | awk '{print $38, $39}')
    [[ $policy == 1 ]] && fifo+="$(ic cat /proc/"$pid"/task/"$task"/comm) (priority $rtprio) "
  done
  echo "VmLck: $vmlck kB; SCHED_FIFO threads: ${fifo:-none}"
  log=$(unit_log lauvsimd 200)
  if [[ $rtprio_hard == unlimited || $rtprio_hard -ge 90 ]] && [[ $memlock_hard == unlimited ]]; then
    grep -qE "Max realtime priority +90 +90" <<<"$limits" || bad "RLIMIT_RTPRIO is not the unit's 90"
    grep -qE "Max locked memory +unlimited +unlimited" <<<"$limits" || bad "RLIMIT_MEMLOCK is not unlimited"
    [[ ${vmlck:-0} -gt 0 ]] || bad "no memory locked"
    [[ $fifo == *"(priority 80)"* ]] || bad "no thread runs SCHED_FIFO at loop.priority 80"
    ! grep -q "running DEGRADED" <<<"$log" || bad "the daemon says it runs degraded"
  else
    echo "the container withholds them: the unit's LimitRTPRIO=90 and LimitMEMLOCK=infinity are capped"
    [[ -z $fifo ]] || bad "a thread runs SCHED_FIFO although RLIMIT_RTPRIO is capped"
    grep -q "running DEGRADED" <<<"$log" || bad "the daemon does not say it runs degraded"
    grep -m2 "hard limit is" <<<"$log" || true
    grep -q "capped by the service manager's own hard limit" <<<"$log" ||
      bad "the daemon's refusal does not name the hard limit as the cap"
  fi
  ;;

# systemctl stop: SIGTERM, a clean exit 0 within TimeoutStopSec, and the
# recording it was writing is complete (lauvsim record-info exits 0).
stop_clean_recording)
  ic sed -i 's|^LAUVSIMD_OPTS=.*|LAUVSIMD_OPTS="--record /var/lib/lauvsim/check.mcap --json-summary /var/lib/lauvsim/summary.json"|' /etc/default/lauvsimd
  echo "# edited by tests/system: kept across the upgrade" | ic tee -a /etc/lauvsim/lauvsimd.yaml >/dev/null
  ic systemctl restart lauvsimd
  sleep 3
  ic systemctl stop lauvsimd
  echo "Result=$(prop lauvsimd Result) ExecMainCode=$(prop lauvsimd ExecMainCode) ExecMainStatus=$(prop lauvsimd ExecMainStatus)"
  [[ $(prop lauvsimd Result) == success ]] || bad "the stop did not end in success"
  [[ $(prop lauvsimd ExecMainStatus) == 0 ]] || bad "lauvsimd did not exit 0"
  log=$(unit_log lauvsimd 50)
  if grep -q "timed out. Killing" <<<"$log"; then
    bad "systemd had to SIGKILL it"
  fi
  ic lauvsim record-info /var/lib/lauvsim/check.mcap || bad "the recording is not complete"
  ic test -s /var/lib/lauvsim/summary.json || bad "no JSON summary"
  ic systemctl start lauvsimd
  ;;

# DDS Security as docs/security.md deploys it: the daemon's identity in
# /etc/lauvsim/security (root's, 0600), the drop-in systemd/lauvsimd-security.conf
# handing it over as credentials. The daemon starts with it, reads it from its
# credentials directory, and its user cannot read the originals.
credentials)
  pki=$LAUV_STATE/pki
  rm -rf "$pki"
  "$here/../../scripts/lauvsim-pki" init "$pki" >/dev/null
  "$here/../../scripts/lauvsim-pki" issue "$pki" daemon --role daemon >/dev/null
  ic install -d -m 0700 /etc/lauvsim/security
  for f in identity_ca.pem cert.pem key.pem permissions_ca.pem governance.p7s permissions.p7s; do
    ic sh -c "umask 077 && cat >/etc/lauvsim/security/$f" <"$pki/identities/daemon/$f"
  done
  d=/etc/systemd/system/lauvsimd.service.d
  ic mkdir -p $d
  ic tee $d/security.conf <"$here/../../systemd/lauvsimd-security.conf" >/dev/null
  ic systemctl daemon-reload
  ic systemctl restart lauvsimd || true
  wait_state lauvsimd 15 active || bad "lauvsimd is not active with the credentials"
  log=$(unit_log lauvsimd 60)
  grep "DDS Security" <<<"$log" | tail -n 1 || echo "$log"
  grep -q "DDS Security on (identity /run/credentials/lauvsimd.service/cert.pem)" <<<"$log" ||
    bad "the daemon did not start with the identity from its credentials"
  if ic runuser -u lauvsim -- cat /etc/lauvsim/security/key.pem >/dev/null 2>&1; then
    bad "the service's user can read the key in /etc/lauvsim/security"
  fi
  # What an administrator put there is theirs: purge would leave it.
  ic rm -rf $d/security.conf /etc/lauvsim/security
  ic systemctl daemon-reload
  ic systemctl reset-failed lauvsimd || true
  ic systemctl restart lauvsimd || true
  wait_state lauvsimd 15 active || bad "lauvsimd is not active again without the drop-in"
  ;;

# A newer package installed over the running service restarts it with the
# new binary and keeps the edited configuration files.
upgrade_keeps_config)
  pid0=$(main_pid)
  # the globs are the container's: its /debs-upgrade is bound from the host
  ic env DEBIAN_FRONTEND=noninteractive sh -c \
    'apt-get install -y -q --no-install-recommends /debs-upgrade/lauvsim_*.deb /debs-upgrade/lauvsim-tools_*.deb /debs-upgrade/lauvsim-shore_*.deb'
  v=$(ic dpkg-query -W -f='${Version}' lauvsim)
  want=$(ic sh -c 'dpkg-deb -f /debs-upgrade/lauvsim_*.deb Version')
  echo "lauvsim $v installed (the upgrade package is $want)"
  [[ $v == "$want" ]] || bad "version $v, want $want"
  wait_state lauvsimd 15 active || bad "lauvsimd is not active after the upgrade"
  pid1=$(main_pid)
  echo "MainPID $pid0 -> $pid1"
  [[ $pid1 != "$pid0" ]] || bad "the service was not restarted by the upgrade"
  ic grep -q '^LAUVSIMD_OPTS="--record' /etc/default/lauvsimd || bad "/etc/default/lauvsimd lost its edit"
  ic grep -q "edited by tests/system" /etc/lauvsim/lauvsimd.yaml || bad "/etc/lauvsim/lauvsimd.yaml lost its edit"
  left=$(ic find /etc/lauvsim /etc/default -name '*.dpkg-*' || true)
  [[ -z $left ]] || bad "dpkg left $left"
  ;;

# 60 s of the default configuration under the unit: the figures for
# docs/deployment.md (printed; nothing here fails on timing).
realtime_60s_figures)
  ic sed -i 's|^LAUVSIMD_OPTS=.*|LAUVSIMD_OPTS="--duration 60 --json-summary /var/lib/lauvsim/run60.json"|' /etc/default/lauvsimd
  ic systemctl restart lauvsimd
  for ((i = 0; i < 900; i++)); do
    [[ $(prop lauvsimd ActiveState) != active ]] && break
    sleep 0.1
  done
  [[ $(prop lauvsimd ExecMainStatus) == 0 ]] || bad "the 60 s run did not exit 0"
  ic cat /var/lib/lauvsim/run60.json >"$LAUV_STATE/run60.json" || bad "no summary of the 60 s run"
  /usr/bin/python3 "$here/print_figures.py" "$LAUV_STATE/run60.json" || bad "the summary has no figures"
  ;;

# Purge removes the packages, their configuration, the user and group, the
# unit and its enablement, and the state and log folders.
purge)
  ic env DEBIAN_FRONTEND=noninteractive apt-get purge -y -q lauvsim lauvsim-tools lauvsim-shore
  left=$(ic dpkg-query -W -f='${db:Status-Abbrev} ${Package}\n' 'lauvsim*' 2>/dev/null | grep -v '^un' || true)
  [[ -z $left ]] || bad "still known to dpkg: $left"
  ic getent passwd lauvsim >/dev/null && bad "the user lauvsim is still there"
  ic getent group lauvsim >/dev/null && bad "the group lauvsim is still there"
  for f in /usr/lib/systemd/system/lauvsimd.service /usr/lib/systemd/system/lauvsim-bridge.service \
    /etc/lauvsim /etc/default/lauvsimd /var/lib/lauvsim /var/log/lauvsim \
    /etc/systemd/system/multi-user.target.wants/lauvsimd.service /usr/sbin/lauvsimd; do
    ic test -e "$f" && bad "$f is still there"
  done
  units=$(ic systemctl list-unit-files --no-legend 'lauvsim*' || true)
  [[ -z $units ]] || bad "systemd still lists: $units"
  running=$(ic sh -c 'grep -lx lauvsimd /proc/[0-9]*/comm 2>/dev/null' || true)
  [[ -z $running ]] || bad "lauvsimd still runs: $running"
  echo "purged: no package, user, group, unit, configuration, state or log left"
  ;;

*)
  echo "unknown check $name"
  exit 2
  ;;
esac
exit $fail
