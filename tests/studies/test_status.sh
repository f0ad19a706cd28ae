#!/usr/bin/env bash
# `status` lists the sample and the campaigns that have a run folder in RUNS, and says how
# many others it left out and how to see them; STATUS_ALL=1 lists every campaign's plan;
# STATUS_ALL is a 0/1 flag, anything else is refused before any work. On the tiny scale:
# the sample and one dry triaxial are run for real (a few seconds), nothing else.
set -euo pipefail
source "$(dirname "$0")/common.sh" "$1" "$2"
trap 'rm -rf "$work"' EXIT
axes=(CONFINEMENTS=5 SUCTIONS=)
runs=$work/runs
campaign "$runs" triaxial-runs "${axes[@]}" > "$work/runs.log" 2>&1 ||
  { cat "$work/runs.log"; fail "the sample and the triaxial run failed"; }
has() { grep -q -- "$1" <<< "$out" || fail "$2: no line matching '$1' in: $out"; }
lacks() { ! grep -q -- "$1" <<< "$out" || fail "$2: a line matches '$1' in: $out"; }

# Default: swcc, hysteresis and accuracy have no folder in RUNS: they are not listed.
out=$(campaign "$runs" status "${axes[@]}")
has '^sample: 1 done, 0 running, 0 failed, 0 pending$' "default"
has '^triaxial: 1 done, 0 running, 0 failed, 0 pending$' "default"
has "^  done     $runs/triaxial/sigma3-5kPa_dry$" "default"
for c in swcc hysteresis accuracy; do lacks "^$c:" "default"; done
lacks "$runs/accuracy" "default"
has '^3 campaigns not shown (no run folder in RUNS): swcc hysteresis accuracy; STATUS_ALL=1 lists them$' "default"

# STATUS_ALL=1: every campaign, the accuracy study's planned runs among them.
out=$(campaign "$runs" status "${axes[@]}" STATUS_ALL=1)
for c in sample triaxial swcc hysteresis; do has "^$c: " "STATUS_ALL=1"; done
has '^accuracy: 0 done, 0 running, 0 failed, [1-9][0-9]* pending$' "STATUS_ALL=1"
has "^  pending  $runs/accuracy/" "STATUS_ALL=1"
lacks 'not shown' "STATUS_ALL=1"

# A RUNS with nothing in it yet: the sample (the first run of every campaign) only.
out=$(campaign "$work/none" status "${axes[@]}")
has '^sample: 0 done, 0 running, 0 failed, 1 pending$' "empty RUNS"
lacks '^triaxial:' "empty RUNS"
has '^4 campaigns not shown (no run folder in RUNS): swcc triaxial hysteresis accuracy; STATUS_ALL=1 lists them$' "empty RUNS"
[ ! -e "$work/none" ] || fail "status made $work/none"

# A flag is 0 or 1: other values are refused (exit 2), naming the variable and the value.
# (The accuracy study's axes cut down: Make then reads its plan in a fraction of the time.)
lean=(ACCURACY_STATES=dry ACCURACY_SIZES= ACCURACY_SAFETY= ACCURACY_INERTIAL= ACCURACY_FLOOR=)
for v in 2 yes ""; do
  set +e
  out=$(campaign "$runs" status "${lean[@]}" STATUS_ALL="$v" 2>&1)
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "STATUS_ALL='$v': exit $code, not 2: $out"
  has "STATUS_ALL='$v' is refused: allowed: 0 or 1 (one value)" "STATUS_ALL='$v'"
done
echo "status: lists the sample and triaxial, not swcc/hysteresis/accuracy; STATUS_ALL=1 lists all"
