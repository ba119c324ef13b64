#!/usr/bin/env bash
# `cmake --install` lays out what the vehicle needs, and the installed daemon
# accepts the installed configuration.
#   check_install.sh CMAKE_COMMAND BUILD_DIR CONFIGURED_PREFIX
# 1. `cmake --install BUILD --prefix TMP`: every file where expected; the
#    installed lauvsimd --check-config on the installed lauvsimd.yaml (which
#    finds vehicles/lauv.yaml next to it) exits 0, also with its commented
#    scenario example switched on.
# 2. DESTDIR=ROOT cmake --install BUILD (the configured prefix, as a package
#    build stages it): `systemd-analyze verify --root=ROOT lauvsimd.service`
#    checks the installed unit against the installed binary. The root gets
#    the machine's *.target units, which verify needs to resolve the unit's
#    dependencies. Skipped (77) only without systemd-analyze.
# Both installs also set DESTDIR, so even an absolute destination (/etc for
# the prefix /usr) stays inside the temporary directory.
set -euo pipefail
cmake=$1 build=$2 configured=$3
fail=0
bad() { echo "FAIL: $*"; fail=1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The GNU rule, independently of GNUInstallDirs: the prefix /usr keeps its
# configuration in /etc, any other prefix P in P/etc.
sysconf_of() { if [[ $1 == /usr ]]; then echo /etc; else echo "$1/etc"; fi; }

echo "== 1. cmake --install --prefix (configured prefix $configured)"
guard=$tmp/guard prefix=$tmp/prefix
DESTDIR=$guard "$cmake" --install "$build" --prefix "$prefix" >"$tmp/install1.log"
p=$guard$prefix
if [[ $configured == /usr ]]; then etc=$guard/etc; else etc=$p/etc; fi
for f in sbin/lauvsimd bin/lauvsim bin/lauvsim-bridge bin/lauvsim-console; do
  [[ -x $p/$f ]] || bad "$f is not installed (or not executable)"
done
for f in lib/systemd/system/lauvsimd.service lib/systemd/system/lauvsim-bridge.service \
  lib/sysusers.d/lauvsim.conf share/lauvsim/scenarios/dive.yaml share/doc/lauvsim/deployment.md \
  share/doc/lauvsim-shore/shore.md lib/sysusers.d/lauvsim-shore.conf; do
  [[ -f $p/$f ]] || bad "$f is not installed"
done
for f in default/lauvsimd lauvsim/lauvsimd.yaml lauvsim/vehicles/lauv.yaml; do
  [[ -f $etc/$f ]] || bad "sysconfdir/$f is not installed"
done
find "$guard" -type f | sed "s|^$guard||" | sort

# Staged files name their final paths (the configured prefix), like DESTDIR.
final_etc=$(sysconf_of "$configured")
unit=$p/lib/systemd/system/lauvsimd.service
want="ExecStart=$configured/sbin/lauvsimd --config $final_etc/lauvsim/lauvsimd.yaml \$LAUVSIMD_OPTS"
got=$(grep '^ExecStart=' "$unit" || true)
[[ $got == "$want" ]] || bad "installed unit has '$got', want '$want'"
want="EnvironmentFile=-$final_etc/default/lauvsimd"
got=$(grep '^EnvironmentFile=' "$unit" || true)
[[ $got == "$want" ]] || bad "installed unit has '$got', want '$want'"
want="ExecStart=$configured/bin/lauvsim-bridge --config $final_etc/lauvsim/bridge/shore-link.yaml"
got=$(grep '^ExecStart=' "$p/lib/systemd/system/lauvsim-bridge.service" || true)
[[ $got == "$want" ]] || bad "installed bridge unit has '$got', want '$want'"
[[ -f $etc/lauvsim/bridge/shore-link.yaml ]] || bad "sysconfdir/lauvsim/bridge/shore-link.yaml is not installed"

yaml=$etc/lauvsim/lauvsimd.yaml
if [[ -x $p/sbin/lauvsimd && -f $yaml ]]; then
  echo "== installed lauvsimd --config $yaml --check-config"
  set +e
  out=$("$p/sbin/lauvsimd" --config "$yaml" --check-config 2>&1)
  rc=$?
  set -e
  echo "$out"
  [[ $rc -eq 0 ]] || bad "--check-config exited $rc"
  [[ $out == *"configuration OK: 1 vehicle(s)"* ]] || bad "--check-config did not report one vehicle"

  # The example `# scenario:` line names the installed scenarios folder; a
  # copy next to the original (so vehicles/ still resolves) switches it on,
  # with the final path mapped to where this install staged it.
  final_scenarios=$configured/share/lauvsim/scenarios
  grep -q "^# scenario: $final_scenarios/dive.yaml" "$yaml" ||
    bad "the scenario example does not name $final_scenarios/dive.yaml"
  sed "s|^# scenario: $final_scenarios/|scenario: $p/share/lauvsim/scenarios/|" "$yaml" \
    >"$etc/lauvsim/with-scenario.yaml"
  set +e
  out=$("$p/sbin/lauvsimd" --config "$etc/lauvsim/with-scenario.yaml" --check-config 2>&1)
  rc=$?
  set -e
  echo "$out"
  [[ $rc -eq 0 && $out == *"scenario "*"dive.yaml"* ]] ||
    bad "the installed configuration with its scenario example does not check (exit $rc)"
fi

echo "== 2. DESTDIR staging, systemd-analyze verify --root"
if ! command -v systemd-analyze >/dev/null; then
  echo "SKIP: systemd-analyze not found (Debian package 'systemd', scripts/install-deps)"
  exit $((fail ? 1 : 77))
fi
root=$tmp/root
DESTDIR=$root "$cmake" --install "$build" >"$tmp/install2.log"
mkdir -p "$root/usr/lib/systemd/system" "$root/etc"
cp -a /usr/lib/systemd/system/*.target "$root/usr/lib/systemd/system/"
set +e
out=$(systemd-analyze verify --root="$root" lauvsimd.service 2>&1)
rc=$?
set -e
echo "${out:-(no output)}"
[[ $rc -eq 0 && -z $out ]] || bad "systemd-analyze verify --root of the installed unit: exit $rc"
exit $fail
