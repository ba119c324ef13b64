#!/usr/bin/env bash
# lintian, Debian's package checker, on the three packages: no error or
# warning, and every informational tag it still reports is printed. The tags
# the project accepts are overridden in packaging/<package>/lintian-overrides,
# each with its reason.
#   check_lintian.sh DEBS_DIR
set -euo pipefail
command -v lintian >/dev/null || { echo "skipped: no lintian (apt-get install lintian)"; exit 77; }
debs=$1
# --allow-root: lintian refuses root otherwise (it unpacks untrusted packages).
# The overridden tags are shown (O:) with the others; the verdict is read from
# the tags, since lintian's --fail-on counts shown overrides as well.
set +e
out=$(lintian --allow-root --info --pedantic --show-overrides "$debs"/*.deb 2>&1)
rc=$?
set -e
echo "$out"
((rc == 0)) || { echo "FAIL: lintian exited $rc"; exit 1; }
bad=$(grep -E '^[EW]: ' <<<"$out" || true)
if [[ -n $bad ]]; then
  echo "FAIL: lintian errors or warnings that are not overridden:"
  echo "$bad"
  exit 1
fi
echo "lintian: no error or warning; $(grep -c '^O: ' <<<"$out" || true) overridden tags (packaging/*/lintian-overrides)"
