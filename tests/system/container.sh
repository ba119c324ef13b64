# The container the system tests boot (sourced by check.sh): a minimal Debian
# 12 made by debootstrap from the Debian archive, booted by systemd-nspawn with
# systemd as its PID 1, on a private network (its DDS stays on its own
# loopback), driven from outside with nsenter (no machined on the development
# machine, so no machinectl; docs/deployment.md, "Tested under a real systemd").
#
# The tree is built once per machine and cached in LAUV_CONTAINER_CACHE
# (default /var/cache/lauvsim/container): the base system, then the packages
# that lauvsim's .debs depend on, installed from the archive (the booted
# container has no network). Each run boots a copy of it, so nothing a test
# installs or changes survives into the next run.

LAUV_CONTAINER_CACHE=${LAUV_CONTAINER_CACHE:-/var/cache/lauvsim/container}
LAUV_CONTAINER_MIRROR=${LAUV_CONTAINER_MIRROR:-http://deb.debian.org/debian}
# Bump when the base tree changes (its stamp is compared, the tree rebuilt).
lauv_base_stamp="bookworm minbase +systemd,systemd-sysv,dbus v1"

# Why this machine cannot run the container tests, or "" if it can.
container_unavailable() {
  [[ $(id -u) -eq 0 ]] || { echo "not root (systemd-nspawn and debootstrap need root)"; return; }
  command -v systemd-nspawn >/dev/null || { echo "no systemd-nspawn (package systemd-container)"; return; }
  command -v nsenter >/dev/null || { echo "no nsenter (package util-linux)"; return; }
  if [[ ! -f $LAUV_CONTAINER_CACHE/base/.stamp ]]; then
    command -v debootstrap >/dev/null || { echo "no debootstrap and no cached tree"; return; }
  fi
  echo ""
}

# The cached base tree, built on first use (about 90 s and 80 MB from the archive).
ensure_base_tree() {
  local base=$LAUV_CONTAINER_CACHE/base
  if [[ -f $base/.stamp && $(cat "$base/.stamp") == "$lauv_base_stamp" ]]; then
    return 0
  fi
  echo "building the container tree in $base (debootstrap, once per machine)"
  rm -rf "$base" "$base.new"
  mkdir -p "$LAUV_CONTAINER_CACHE"
  debootstrap --variant=minbase --include=systemd,systemd-sysv,dbus bookworm "$base.new" \
    "$LAUV_CONTAINER_MIRROR" >"$LAUV_CONTAINER_CACHE/debootstrap.log" 2>&1 ||
    { tail -20 "$LAUV_CONTAINER_CACHE/debootstrap.log"; return 1; }
  echo "$lauv_base_stamp" >"$base.new/.stamp"
  mv "$base.new" "$base"
}

# The first alternative of every Depends entry of the given .debs that is not
# one of them: what the booted container (no network) must already have.
package_dependencies() {
  local deb own=()
  for deb in "$@"; do own+=("$(dpkg-deb -f "$deb" Package)"); done
  for deb in "$@"; do dpkg-deb -f "$deb" Depends | tr ',' '\n'; done |
    sed -E 's/\|.*//; s/\(.*\)//; s/[[:space:]]//g' | grep -v '^$' | sort -u |
    grep -vxF -f <(printf '%s\n' "${own[@]}")
}

# Installs into the cached tree the dependencies it lacks (apt-get inside
# systemd-nspawn with the host's network: the Debian archive only).
ensure_dependencies() {
  local base=$LAUV_CONTAINER_CACHE/base missing=() p have
  # Installed package names and what they provide (libspdlog1.10 provides
  # libspdlog1.10-fmt9), one per line.
  have=$(dpkg-query --admindir="$base/var/lib/dpkg" -W \
    -f='${db:Status-Status} ${Package},${Provides}\n' | awk '$1 == "installed" {print $2}' |
    tr ',' '\n' | sed -E 's/\(.*\)//; s/[[:space:]]//g' | sort -u)
  for p in $(package_dependencies "$@"); do
    grep -qxF "$p" <<<"$have" || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  echo "installing into the cached tree: ${missing[*]}"
  systemd-nspawn -q -D "$base" --register=no --keep-unit --pipe \
    sh -c "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends ${missing[*]}" \
    >"$LAUV_CONTAINER_CACHE/dependencies.log" 2>&1 ||
    { tail -20 "$LAUV_CONTAINER_CACHE/dependencies.log"; return 1; }
}

# Boots a copy of the cached tree; STATE/leader is its PID 1 (on the host).
# Extra arguments go to systemd-nspawn (binds).
boot_container() {
  local state=$1
  shift
  rm -rf "$state/tree"
  cp -a --reflink=auto "$LAUV_CONTAINER_CACHE/base" "$state/tree"
  # The limits the unit asks for (LimitRTPRIO=90, LimitMEMLOCK=infinity) get
  # through only if the container's PID 1 may raise its hard limits
  # (CAP_SYS_RESOURCE, which nspawn keeps if this shell has it) or already has
  # them: --rlimit gives them. On a machine whose root lacks the capability
  # (the development VM: RTPRIO 0, MEMLOCK 8 MiB) neither works, nspawn says
  # nothing, and the realtime_limits check checks the degraded path instead.
  systemd-nspawn -D "$state/tree" --boot --private-network --register=no --keep-unit \
    --console=pipe --machine=lauvsim-test --rlimit=RTPRIO=95 --rlimit=MEMLOCK=infinity \
    "$@" >"$state/boot.log" 2>&1 </dev/null &
  echo $! >"$state/nspawn"
  local nspawn=$! leader="" i
  for ((i = 0; i < 100; i++)); do
    leader=$(pgrep -P "$nspawn" -x systemd || true)
    [[ -n $leader ]] && break
    sleep 0.1
  done
  [[ -n $leader ]] || { echo "the container did not start"; cat "$state/boot.log"; return 1; }
  echo "$leader" >"$state/leader"
  # systemctl answers once PID 1 has set up its private socket; then --wait
  # returns when the boot is done (running, or degraded if a unit failed).
  local status=""
  for ((i = 0; i < 600; i++)); do
    nsenter -t "$leader" -a test -S /run/systemd/private 2>/dev/null && break
    sleep 0.1
  done
  status=$(timeout 90 nsenter -t "$leader" -a systemctl is-system-running --wait 2>&1 || true)
  echo "container booted: systemd is $status (PID 1 is host PID $leader)"
  [[ $status == running ]] || { nsenter -t "$leader" -a systemctl --failed --no-pager; return 1; }
}

# Runs a command inside the booted container (all its namespaces, as root).
in_container() { nsenter -t "$(cat "$LAUV_STATE/leader")" -a "$@"; }

shutdown_container() {
  local state=$1 nspawn i
  [[ -f $state/nspawn ]] || return 0
  nspawn=$(cat "$state/nspawn")
  if kill -0 "$nspawn" 2>/dev/null; then
    kill -TERM "$nspawn"  # systemd-nspawn asks the container's systemd to power off
    for ((i = 0; i < 300 && $(kill -0 "$nspawn" 2>/dev/null && echo 1 || echo 0); i++)); do
      sleep 0.1
    done
    kill -KILL "$nspawn" 2>/dev/null || true
  fi
  rm -f "$state/nspawn" "$state/leader"
  rm -rf "$state/tree"
}
