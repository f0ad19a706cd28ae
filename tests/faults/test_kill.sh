#!/usr/bin/env bash
# kill -9 of a run at random moments while it writes (docs/file-formats.md, "A run's
# folder"): after each kill no final-named file is corrupt (every .h5 opens with h5dump,
# every .vtp/.pvd is complete XML); a complete run first, then each next run goes into the same folder, and a last,
# shorter rerun there completes with no .part left anywhere (vtk/ included) and no VTK
# file of an earlier run beside its own.
#   test_kill.sh SOLVE SRC [SEED]   (the seed is printed, to replay a failure)
SOLVE=$1
SRC=$2
SEED=${3:-$$}
source "$SRC/tests/faults/lib.sh"
SCENE=$SRC/studies/scenes/tiny.toml
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
RANDOM=$SEED
echo "# seed $SEED"
# VTK on and a save_state stage; the whole program takes about 1.5 s.
args=(--quiet --set output.vtk=true
  --set 'stages=["generate","compact","save_state","friction","triaxial"]')
# First a complete run: the folder then holds a full set of results for the kills to leave
# beside their own partial ones.
"$SOLVE" run "$SCENE" --out "$T/k" "${args[@]}" > /dev/null 2>&1
check "complete first run exits 0" test $? -eq 0
for attempt in 1 2 3 4 5 6; do
  ms=$((50 + RANDOM % 1500))
  "$SOLVE" run "$SCENE" --out "$T/k" "${args[@]}" > /dev/null 2>&1 &
  pid=$!
  sleep "$(printf '0.%03d' $ms)"
  kill -9 $pid 2> /dev/null
  wait $pid 2> /dev/null
  check "kill $attempt at ${ms} ms: no final-named corrupt file" folder_intact "$T/k"
done
# A shorter rerun (fewer snapshots than the killed ones may have written).
"$SOLVE" run "$SCENE" --out "$T/k" "${args[@]}" --set loading.max_axial_strain=0.02 \
  > "$T/rerun.log" 2>&1
check "rerun in the killed run's folder exits 0" test $? -eq 0
check "rerun's run.h5 reads" bash -c "h5dump -H '$T/k/run.h5' > /dev/null"
check "rerun's folder intact" folder_intact "$T/k"
check "no .part left after the rerun" no_part "$T/k"
check "every VTK file is the rerun's (indexed by its run.pvd)" vtk_indexed "$T/k"
finish
