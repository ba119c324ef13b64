#!/usr/bin/env bash
# For the prefix /usr (a Debian package) the configuration goes to /etc, not
# /usr/etc, and the installed unit is the file in the tree, byte for byte.
#   check_install_usr.sh CMAKE_COMMAND SOURCE_DIR GENERATOR LAUVSIMD_BINARY
# Configures a throwaway tree with -DCMAKE_INSTALL_PREFIX=/usr and installs
# only the components that need no compiled program (lauvsim-config,
# lauvsim-systemd) into DESTDIR; the built lauvsimd then checks the staged
# /etc/lauvsim/lauvsimd.yaml.
set -euo pipefail
cmake=$1 source=$2 generator=$3 binary=$4
fail=0
bad() { echo "FAIL: $*"; fail=1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$cmake" -S "$source" -B "$tmp/build" -G "$generator" -DCMAKE_INSTALL_PREFIX=/usr \
  -DLAUV_BUILD_TESTS=OFF -DLAUV_BUILD_BENCH=OFF >"$tmp/configure.log" ||
  { cat "$tmp/configure.log"; echo "FAIL: configure with the prefix /usr"; exit 1; }
root=$tmp/root
for c in lauvsim-config lauvsim-systemd; do
  DESTDIR=$root "$cmake" --install "$tmp/build" --component "$c" >>"$tmp/install.log"
done
find "$root" -type f | sed "s|^$root||" | sort

for f in /etc/lauvsim/lauvsimd.yaml /etc/lauvsim/vehicles/lauv.yaml /etc/default/lauvsimd \
  /usr/lib/systemd/system/lauvsimd.service /usr/lib/sysusers.d/lauvsim.conf \
  /usr/share/lauvsim/scenarios/dive.yaml /usr/share/doc/lauvsim/deployment.md; do
  [[ -f $root$f ]] || bad "$f is not installed"
done
[[ ! -e $root/usr/etc ]] || bad "something was installed below /usr/etc"
cmp "$source/systemd/lauvsimd.service" "$root/usr/lib/systemd/system/lauvsimd.service" ||
  bad "the installed unit differs from systemd/lauvsimd.service"
cmp "$source/systemd/lauvsimd.default" "$root/etc/default/lauvsimd" ||
  bad "the installed /etc/default/lauvsimd differs from systemd/lauvsimd.default"
cmp "$source/config/vehicles/lauv.yaml" "$root/etc/lauvsim/vehicles/lauv.yaml" ||
  bad "the installed vehicle file differs from config/vehicles/lauv.yaml"

set +e
out=$("$binary" --config "$root/etc/lauvsim/lauvsimd.yaml" --check-config 2>&1)
rc=$?
set -e
echo "$out"
[[ $rc -eq 0 ]] || bad "lauvsimd --check-config on the staged /etc/lauvsim/lauvsimd.yaml exited $rc"
exit $fail
