#!/usr/bin/env bash
# A killed campaign, started again, redoes only its unfinished runs: the finished run
# files are kept byte for byte (same modification time, not rerun), the interrupted run
# leaves no run.h5 behind, and the completed campaign equals one that was never killed.
# Then the two other halves of "what is redone": rebuilding the solver (a newer binary)
# redoes nothing, and changing a run's parameters (here the base scene) redoes it.
set -euo pipefail
source "$(dirname "$0")/common.sh" "$1" "$2"
trap 'rm -rf "$work"' EXIT
axes=(CONFINEMENTS="5 10 20" SUCTIONS="")
runs=$work/killed

# Start the campaign in its own process group, one run at a time, and kill the group
# (make and the solver it runs) once the sample and one triaxial are done.
setsid bash -c "$(declare -f campaign); src='$src' build='$build' campaign '$runs' -j1 triaxial \
  CONFINEMENTS='5 10 20' SUCTIONS=''" > "$work/first.log" 2>&1 &
pid=$!
for _ in $(seq 600); do
  n=$( (find "$runs/triaxial" -name run.h5 2>/dev/null || true) | wc -l)
  [ "$n" -ge 1 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
kill -TERM -- -"$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
done_runs=$(find "$runs" -name run.h5 | sort)
[ -n "$done_runs" ] || fail "no run finished before the kill (see $work/first.log)"
[ "$(echo "$done_runs" | wc -l)" -lt 4 ] || fail "the campaign finished before it was killed"
declare -A mtime
for f in $done_runs; do mtime[$f]=$(stat -c %Y.%y "$f"); done

# The kill may land after make started the next run: its fresh run.h5.part would read as
# running for RUNNING_MINUTES; with 0 every leftover part file reads as interrupted.
status=$(RUNNING_MINUTES=0 campaign "$runs" status "${axes[@]}")
grep -Eq '^triaxial: [0-9]+ done, 0 running, 0 failed, [1-9][0-9]* pending' <<< "$status" ||
  fail "status shows no pending triaxial run after the kill: $status"
campaign "$runs" -j2 triaxial "${axes[@]}" > "$work/second.log" 2>&1 || { cat "$work/second.log"; fail "the restarted campaign failed"; }
for f in $done_runs; do
  [ "$(stat -c %Y.%y "$f")" = "${mtime[$f]}" ] || fail "$f was redone"
  grep -q -- "--out $(dirname "$f") " "$work/second.log" && fail "$(dirname "$f") was rerun"
done
for c in 5 10 20; do [ -f "$runs/triaxial/sigma3-${c}kPa_dry/run.h5" ] || fail "sigma3-${c}kPa_dry not done"; done
status=$(campaign "$runs" status "${axes[@]}")
grep -q '^triaxial: 3 done, 0 running, 0 failed, 0 pending' <<< "$status" ||
  fail "status does not report the campaign done: $status"

# The interrupted-and-resumed campaign equals an uninterrupted one (same thread count).
campaign "$work/clean" -j2 triaxial "${axes[@]}" > "$work/clean.log" 2>&1
for c in 5 10 20; do
  same_results "$runs/triaxial/sigma3-${c}kPa_dry/run.h5" "$work/clean/triaxial/sigma3-${c}kPa_dry/run.h5"
done
# A newer solver binary is an order-only prerequisite: nothing is redone.
touch "$build/solver/pendular-solve"
campaign "$runs" -j2 triaxial "${axes[@]}" > "$work/third.log" 2>&1
! grep -q 'pendular-solve run' "$work/third.log" || fail "a rebuilt solver redid runs"

# A changed parameter: the run (and the sample, whose effective scene holds every key)
# is redone, and shows the new value; unchanged, nothing is redone.
cp "$src/studies/scenes/tiny.toml" "$work/base.toml"
one=(BASE_SCENE="$work/base.toml" CONFINEMENTS="10" SUCTIONS="")
campaign "$work/param" -j2 triaxial-runs "${one[@]}" > /dev/null 2>&1
sed -i 's/^max_axial_strain = .*/max_axial_strain = 0.05/' "$work/base.toml"
campaign "$work/param" -j2 triaxial-runs "${one[@]}" > "$work/changed.log" 2>&1
grep -q -- "--out $work/param/triaxial/sigma3-10kPa_dry " "$work/changed.log" ||
  fail "a changed max_axial_strain did not redo the run"
grep -q '^max_axial_strain = 0.05$' "$work/param/triaxial/sigma3-10kPa_dry/scene.toml" ||
  fail "the run's scene.toml does not hold the new value"
campaign "$work/param" -j2 triaxial-runs "${one[@]}" > "$work/unchanged.log" 2>&1
! grep -q 'pendular-solve run' "$work/unchanged.log" || fail "an unchanged campaign redid runs"

echo "resume: $(echo "$done_runs" | wc -l) run(s) kept, the others redone; results equal an uninterrupted campaign"
