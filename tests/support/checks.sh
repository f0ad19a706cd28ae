# Shared by the shell tests (sourced): check() counts a named condition, refused() is the
# contract of invalid input (exit 2 and a message holding every expected text), finish()
# prints the plain "N passed, N failed" line and fails when any check did.
fails=0
passes=0
check() { # description, command...
  local what=$1
  shift
  if "$@"; then echo "ok   - $what"; passes=$((passes + 1)); else echo "FAIL - $what"; fails=$((fails + 1)); fi
}
refused() { # expected-substring..., then -- and the command (at most 60 s: a refusal is quick)
  local needles=()
  while [ "$1" != "--" ]; do needles+=("$1"); shift; done
  shift
  local out rc
  out=$(timeout 60 "$@" 2>&1); rc=$?
  [ $rc -eq 2 ] || { echo "  exit $rc, expected 2: $out"; return 1; }
  for n in "${needles[@]}"; do
    [[ "$out" == *"$n"* ]] || { echo "  message lacks '$n': $out"; return 1; }
  done
}
finish() {
  echo "$passes passed, $fails failed"
  [ $fails -eq 0 ]
}
