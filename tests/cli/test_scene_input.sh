#!/usr/bin/env bash
# Hostile scene input through the pendular-solve command line: every case is refused with
# exit 2 before any work (no --out folder made, nothing written elsewhere), the message
# naming the key or the file, the value and what is allowed (docs/scenes.md).
set -u
SOLVE=$1
SRC=$2
SCENE=$SRC/tests/regression/small-triaxial.toml
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
source "$SRC/tests/support/checks.sh"
SAVE=(--set 'stages=["generate","save_state"]' --set particles.count=40 -q)

# Output names stay inside --out and off the run's own files.
mkdir -p "$T/run"
echo precious > "$T/run/victim.txt" # what '../victim.txt' names from --out $T/run/a
check "state_file '../victim.txt' refused" \
  refused "output.state_file" "../victim.txt" "a file name inside --out" -- \
  "$SOLVE" run "$SCENE" --out "$T/run/a" "${SAVE[@]}" --set 'output.state_file="../victim.txt"'
check "victim file untouched" grep -qx precious "$T/run/victim.txt"
check "refused run made no folder" test ! -e "$T/run/a"
check "absolute state_file refused" refused "output.state_file" "'$T/run/victim.txt'" -- \
  "$SOLVE" run "$SCENE" --out "$T/run/b" "${SAVE[@]}" --set "output.state_file=$T/run/victim.txt"
check "victim file still untouched" grep -qx precious "$T/run/victim.txt"
for name in run.h5.part run.h5 run.failed.h5 run.pvd run.log .run.lock vtk state.h5.part sub/s.h5; do
  check "state_file '$name' refused" refused "output.state_file" "'$name'" -- \
    "$SOLVE" run "$SCENE" --out "$T/run/c" "${SAVE[@]}" --set "output.state_file=$name"
done
"$SOLVE" run "$SCENE" --out "$T/run/ok" "${SAVE[@]}" --set output.vtk=false \
  --set 'output.state_file="sample 1.h5"' > "$T/ok.log" 2>&1
check "a plain state_file name is written inside --out" test -f "$T/run/ok/sample 1.h5"
check "nothing else named like it outside --out" test ! -e "$T/run/sample 1.h5"

# The scene path: a directory, a device, an over-long pipe.
mkdir -p "$T/scene-dir"
check "a directory as the scene is refused" refused "is a directory" -- \
  "$SOLVE" run "$T/scene-dir" --out "$T/d"
check "/dev/zero as the scene is refused" refused "/dev/zero" "not a regular file" "1048576 bytes" -- \
  "$SOLVE" scene /dev/zero
check "a pipe over 1 MiB is refused" refused "larger than 1048576 bytes" -- \
  "$SOLVE" scene <(head -c 1100000 /dev/zero)
check "a scene from a pipe is read" bash -c "'$SOLVE' scene <(cat '$SCENE') | grep -q 'count = 500'"

# Control characters and NULs are shown escaped, never raw.
printf '[particles]\ncount = 5\000\033[2J\n' > "$T/ctl.toml"
check "NUL and ESC in a value are refused" refused "particles.count" '5\x00\x1b[2J' -- \
  "$SOLVE" run "$T/ctl.toml" --out "$T/e"
raw_controls=$("$SOLVE" run "$T/ctl.toml" --out "$T/e" 2>&1 | tr -dc '\000-\011\013-\037\177' | wc -c)
check "the message holds no raw control character ($raw_controls)" test "$raw_controls" -eq 0

# Clouds the generation cannot place are refused before work.
check "one sphere in a box narrower than it refused" \
  refused "'particles.count' = '1'" "not wider than the largest sphere" "particles.count ≥ 2" -- \
  "$SOLVE" run "$SCENE" --out "$T/f" --set particles.count=1
check "equal spheres at the default solid fraction refused" \
  refused "'particles.radius_max' = '2e-05'" "jams below solid fraction 0.3 " -- \
  "$SOLVE" run "$SCENE" --out "$T/g" --set particles.radius_min=2e-5 --set particles.radius_max=2e-5

# A small cloud that its seed's radii cannot place (2-5 spheres at the default radii fit for
# some seeds only): the placement is tried before anything is created, never failed mid-run.
check "a cloud its seed cannot place refused before work" \
  refused "'particles.count' = '3'" "particles.seed = 3" "could not place sphere 2 of 3" -- \
  "$SOLVE" run "$SCENE" --out "$T/h" --set particles.count=3 --set particles.seed=3
check "the refused cloud created nothing" test ! -e "$T/h"
"$SOLVE" run "$SCENE" --out "$T/h2" -q --set particles.count=3 --set particles.seed=1 \
  --set engine.max_steps=5 --set output.vtk=false > /dev/null 2>&1
check "the same count with a seed that places it runs" test $? -eq 0

# A key given twice through --set: the last value is used, and the effective scene says so.
"$SOLVE" scene "$SCENE" --set engine.damping=0.1 --set engine.damping=0.3 > "$T/twice.toml"
check "repeated --set: the last value is used" grep -qx 'damping = 0.3' "$T/twice.toml"
check "repeated --set: recorded in the effective scene" \
  grep -q '^# --set engine.damping given 2 times: the last (0.3) is used' "$T/twice.toml"
twice_run=$("$SOLVE" run "$SCENE" --out "$T/twice" -q --set engine.max_steps=5 --set engine.max_steps=7 \
  --set output.vtk=false 2>&1)
check "repeated --set: run says which value it uses" \
  test "$twice_run" = "pendular-solve: note: --set engine.max_steps given 2 times: the last (7) is used"

finish
