# Shared by the unit checks (sourced): systemd-analyze verify and security of
# a unit, and the system calls its SystemCallFilter= allows. The caller sets
# `set -euo pipefail`, defines bad() (records a failure) and owns $tmp.

# unit_value KEY UNIT_FILE: the last KEY= setting (the one systemd uses), or "".
unit_value() { sed -n "s/^$1=//p" "$2" | tail -n1; }

# verify_unit UNIT_FILE NAME: no complaint that mentions NAME.
verify_unit() {
  local file=$1 name=$2 out rc
  echo "== systemd-analyze verify $name"
  set +e
  out=$(systemd-analyze verify "$file" 2>&1)
  rc=$?
  set -e
  echo "${out:-(no output)}"
  [[ $rc -eq 0 ]] || bad "systemd-analyze verify exited $rc"
  # Other units on the machine may draw remarks; none may be about this one.
  if grep -q "$name" <<<"$out"; then bad "systemd-analyze verify complains about $name"; fi
}

# security_at_most UNIT_FILE MAX: the offline exposure score is <= MAX.
security_at_most() {
  local file=$1 max=$2 name out score
  name=$(basename "$file")
  echo "== systemd-analyze security --offline=yes $name"
  out=$(systemd-analyze security --offline=yes --no-pager "$file" 2>&1) ||
    bad "systemd-analyze security exited $?"
  grep -E '^(✗|→)' <<<"$out" || true
  score=$(sed -n "s/.*Overall exposure level for ${name//./\\.}: \([0-9.]*\).*/\1/p" <<<"$out")
  if [[ -z $score ]]; then
    echo "$out"
    bad "no 'Overall exposure level for $name' line"
  elif awk -v s="$score" -v m="$max" 'BEGIN { exit !(s <= m) }'; then
    echo "exposure $score <= $max"
  else
    bad "exposure $score > $max"
  fi
}

# expand_filter GROUP_OR_CALL: the calls it stands for, groups expanded
# recursively as systemd-analyze syscall-filter lists them.
expand_filter() {
  local x
  if [[ $1 == @* ]]; then
    systemd-analyze syscall-filter --no-pager "$1" | sed -n 's/^    \([^# ].*\)$/\1/p' |
      while read -r x; do expand_filter "$x"; done
  else
    echo "$1"
  fi
}

# allowed_syscalls UNIT_FILE OUT: the calls the unit's filter allows, one per
# line (allow lists and ~deny lists in order).
allowed_syscalls() {
  local unit=$1 out=$2 line g
  : >"$out"
  while read -r line; do
    : >"$out.part"
    for g in ${line#\~}; do
      expand_filter "$g" >>"$out.part" || bad "cannot expand '$g' with systemd-analyze syscall-filter"
    done
    if [[ $line == '~'* ]]; then
      comm -23 <(sort -u "$out") <(sort -u "$out.part") >"$out.new"
    else
      sort -u "$out" "$out.part" >"$out.new"
    fi
    mv "$out.new" "$out"
  done < <(sed -n 's/^SystemCallFilter=//p' "$unit")
  echo "the unit allows $(wc -l <"$out") system calls"
  [[ -s $out ]] || bad "no SystemCallFilter= allow list in $unit"
}

# used_within STRACE_FILE ALLOWED_FILE WHAT: every call in the trace is allowed.
used_within() {
  local trace=$1 allowed=$2 what=$3 missing
  sed -n 's/^[0-9]\+ \+\([a-z_0-9]\+\)(.*/\1/p' "$trace" | sort -u >"$trace.used"
  echo "$what used $(wc -l <"$trace.used") distinct system calls:"
  tr '\n' ' ' <"$trace.used"
  echo
  missing=$(comm -23 "$trace.used" "$allowed")
  if [[ -n $missing ]]; then
    bad "used but not allowed by the unit's SystemCallFilter=: $missing"
  else
    echo "all allowed"
  fi
}
