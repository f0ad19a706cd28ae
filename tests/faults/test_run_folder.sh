#!/usr/bin/env bash
# A run owns its --out folder (docs/file-formats.md, "A run's folder"):
#  - a second run into a folder a run is writing is refused (exit 2, naming the folder and
#    the holder's pid) and leaves the first run's files alone; the first completes with a
#    readable run.h5;
#  - a new run removes an earlier run's results (run.h5, state file, vtk/, *.part), so a
#    failed rerun does not stand beside the old results and the status script says failed;
#  - a read-only --out is refused with a message, not an abort.
#   test_run_folder.sh SOLVE SRC
SOLVE=$1
SRC=$2
source "$SRC/tests/faults/lib.sh"
SCENE=$SRC/studies/scenes/tiny.toml
T=$(mktemp -d)
cleanup() {
  mountpoint -q "$T/ro" && umount "$T/ro"
  rm -rf "$T"
}
trap cleanup EXIT

# -- Concurrent runs. The first is seen writing (its run.h5.part exists) before the second
# starts; the tiny scene's full program takes about 1.5 s, the refusal milliseconds.
"$SOLVE" run "$SCENE" --out "$T/c" --quiet --set output.vtk=true > "$T/c1.log" 2>&1 &
first=$!
for _ in $(seq 200); do [ -e "$T/c/run.h5.part" ] && break; sleep 0.01; done
"$SOLVE" run "$SCENE" --out "$T/c" --quiet --set output.vtk=true > "$T/c2.log" 2>&1
rc2=$?
wait $first
rc1=$?
check "second run into a busy folder refused with exit 2" test $rc2 -eq 2
check "refusal names the folder and the first run's pid" \
  grep -q "'$T/c' is in use by another run (pid $first," "$T/c2.log"
check "first run completes (exit 0)" test $rc1 -eq 0
check "first run's run.h5 reads (h5dump -H)" bash -c "h5dump -H '$T/c/run.h5' > /dev/null"
check "first run's status is completed" bash -c "h5dump -a /status '$T/c/run.h5' | grep -q completed"
check "first run's folder intact" folder_intact "$T/c"
check "only the first run wrote the log" test "$(grep -c 'pendular-solve .*: run' "$T/c/run.log")" -eq 1

# -- Stale results. A completed run with a state file and VTK, a killed run's leftovers,
# then a rerun that fails: nothing of the earlier run may remain beside the failure.
"$SOLVE" run "$SCENE" --out "$T/s" --quiet --set output.vtk=true \
  --set 'stages=["generate","compact","save_state"]' > /dev/null 2>&1
check "earlier run left run.h5 and state.h5" test -f "$T/s/run.h5" -a -f "$T/s/state.h5"
touch "$T/s/run.h5.part" "$T/s/vtk/0009_triaxial_particles.vtp.part" "$T/s/state.h5.part"
echo "# campaign file" > "$T/s/scene.toml"
"$SOLVE" run "$SCENE" --out "$T/s" --quiet --set output.vtk=true --set equilibrium.max_steps=100 \
  > "$T/s.log" 2>&1
check "failing rerun exits 1" test $? -eq 1
check "no stale run.h5 beside the failed rerun" test ! -e "$T/s/run.h5"
check "the rerun's run.failed.h5 is there" test -f "$T/s/run.failed.h5"
check "no stale state.h5" test ! -e "$T/s/state.h5"
check "no stale .part (vtk/*.vtp.part included)" no_part "$T/s"
check "vtk/ holds only the rerun's files" bash -c "ls '$T/s/vtk' | grep -qv '^0000_generate' && exit 1 || exit 0"
check "scene.toml kept" grep -q "campaign file" "$T/s/scene.toml"
check "run.log records what was removed" grep -q "removed an earlier run's outputs: run.h5 run.pvd state.h5 .*vtk/" "$T/s/run.log"
status=$(bash "$SRC/scripts/campaign-status.sh" "c:$T/s")
check "campaign status says failed, not done" grep -q "0 done, 0 running, 1 failed" <<< "$status"

# A --from state in the folder itself is the input, not a stale output: it stays.
"$SOLVE" run "$SCENE" --out "$T/f" --quiet --set output.vtk=false \
  --set 'stages=["generate","save_state"]' > /dev/null 2>&1
"$SOLVE" run "$SCENE" --out "$T/f" --quiet --set output.vtk=false --from "$T/f/state.h5" \
  --set 'stages=["friction"]' --set equilibrium.max_steps=100 > /dev/null 2>&1
check "a --from state in the folder is kept" bash -c "h5dump -H '$T/f/state.h5' > /dev/null"

# -- Read-only existing --out (root ignores permissions: a tmpfs remounted read-only).
mkdir -p "$T/ro"
if mount -t tmpfs -o size=1m tmpfs "$T/ro" 2> /dev/null; then
  mkdir "$T/ro/out" && echo old > "$T/ro/out/run.log" && mount -o remount,ro "$T/ro"
  out=$("$SOLVE" run "$SCENE" --out "$T/ro/out" --quiet 2>&1)
  rc=$?
  check "read-only --out refused with exit 2" test $rc -eq 2
  check "refusal names --out and the reason" grep -q "'$T/ro/out' is not writable.*Read-only file system" <<< "$out"
  check "read-only --out unchanged" test "$(cat "$T/ro/out/run.log")" = old
else
  echo "skip - read-only --out: mount not permitted here"
fi
finish
