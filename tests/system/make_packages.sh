#!/usr/bin/env bash
# The .debs the container tests install: this build tree's packages, and the
# same built as Debian revision 2, the "newer package" of the upgrade check.
#   make_packages.sh CPACK CPACK_CONFIG DEBS_DIR UPGRADE_DIR
set -euo pipefail
cpack=$1 config=$2 debs=$3 upgrade=$4
rm -rf "$debs" "$upgrade"
"$cpack" --config "$config" -B "$debs" >"$debs.log" 2>&1 || { cat "$debs.log"; exit 1; }
"$cpack" --config "$config" -B "$upgrade" -D CPACK_DEBIAN_PACKAGE_RELEASE=2 >"$upgrade.log" 2>&1 ||
  { cat "$upgrade.log"; exit 1; }
fail=0
for dir in "$debs" "$upgrade"; do
  for p in lauvsim lauvsim-tools lauvsim-shore; do
    f=$(ls "$dir"/${p}_*.deb 2>/dev/null || true)
    if [[ -z $f ]]; then
      echo "FAIL: no $p package in $dir"
      fail=1
      continue
    fi
    echo "$(basename "$f"): $(dpkg-deb -f "$f" Version), Depends: $(dpkg-deb -f "$f" Depends)"
  done
done
[[ $(dpkg-deb -f "$upgrade"/lauvsim_*.deb Version) != $(dpkg-deb -f "$debs"/lauvsim_*.deb Version) ]] ||
  { echo "FAIL: the upgrade package has the same version"; fail=1; }
exit $fail
