#!/usr/bin/env bash
# The sysusers.d file creates the user the unit runs as: a system user
# (UID below 1000, Debian's SYS_UID_MAX) with its own group, the unit's state
# directory as home and no login shell. Applied to an empty temporary root.
#   check_sysusers.sh SYSUSERS_FILE UNIT
set -euo pipefail
sysusers=$(realpath "$1") unit=$2
if ! command -v systemd-sysusers >/dev/null; then
  echo "SKIP: systemd-sysusers not found (Debian package 'systemd', scripts/install-deps)"
  exit 77
fi
fail=0
bad() { echo "FAIL: $*"; fail=1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/etc"
systemd-sysusers --root="$tmp" "$sysusers"

user=$(sed -n 's/^User=//p' "$unit")
group=$(sed -n 's/^Group=//p' "$unit")
entry=$(grep "^$user:" "$tmp/etc/passwd" || true)
echo "passwd: ${entry:-(none)}"
[[ -n $entry ]] || { echo "FAIL: no user '$user' (the unit's User=)"; exit 1; }
IFS=: read -r _ _ uid gid _ home shell <<<"$entry"
((uid > 0 && uid < 1000)) || bad "UID $uid is not a system UID (1..999)"
gentry=$(grep "^$group:" "$tmp/etc/group" || true)
echo "group: ${gentry:-(none)}"
[[ -n $gentry && $(cut -d: -f3 <<<"$gentry") == "$gid" ]] ||
  bad "the user's primary group $gid is not the unit's Group=$group"
state=/var/lib/$(sed -n 's/^StateDirectory=//p' "$unit")
[[ $home == "$state" ]] || bad "home $home is not the unit's StateDirectory $state"
[[ $shell == */nologin ]] || bad "shell $shell allows a login"
grep -q "^$user:[!*]" "$tmp/etc/shadow" || bad "the user has a usable password"
exit $fail
