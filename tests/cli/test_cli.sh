#!/usr/bin/env bash
# The pendular-solve contract (DESIGN.md): invalid input refused with exit 2 before any
# work, naming the key/option, the value and the allowed range; a successful run leaves
# run.h5 (never .part), vtk/ and run.pvd; a failed run exits non-zero, leaves no run.h5
# and keeps what it recorded in run.failed.h5 with status "failed".
set -u
SOLVE=$1
SRC=$2
SCENE=$SRC/tests/regression/small-triaxial.toml
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
source "$SRC/tests/support/checks.sh"

check "out-of-range key refused with key, value and range" \
  refused "particles.count" "'0'" "[1, 10000000]" -- "$SOLVE" run "$SCENE" --out "$T/a" --set particles.count=0
check "refused run created nothing" test ! -e "$T/a"
check "unknown key refused by name" refused "loading.nope" -- "$SOLVE" run "$SCENE" --out "$T/b" --set loading.nope=1
check "bad thread count refused" refused "--threads" "[1, 1024]" -- "$SOLVE" run "$SCENE" --out "$T/c" --threads 0
check "missing state file refused" refused "--from" -- "$SOLVE" run "$SCENE" --out "$T/d" --from "$T/none.h5" --set 'stages=["triaxial"]'
check "missing scene file refused" refused "cannot be read" -- "$SOLVE" run "$T/none.toml" --out "$T/e"
printf '[particles]\ncount = 10\n[particles]\nseed = 3\n' > "$T/dup.toml"
check "duplicated section refused" refused "[particles]" "twice" -- "$SOLVE" run "$T/dup.toml" --out "$T/f"
printf '[particles]\nradius_min = nan\n' > "$T/nan.toml"
check "NaN refused" refused "particles.radius_min" "nan" -- "$SOLVE" run "$T/nan.toml" --out "$T/g"

# A short successful run (step limit) with outputs.
"$SOLVE" run "$SCENE" --out "$T/ok" -q --set engine.max_steps=600 --set output.vtk=true > "$T/ok.log" 2>&1
check "step-limited run exits 0" test $? -eq 0
check "run.h5 exists" test -f "$T/ok/run.h5"
check "no .part left" test ! -e "$T/ok/run.h5.part"
check "run.pvd exists" test -f "$T/ok/run.pvd"
check "vtk particle file exists" bash -c "ls '$T'/ok/vtk/*_particles.vtp > /dev/null"
check "run.log exists" test -s "$T/ok/run.log"
if command -v h5dump > /dev/null; then
  check "h5dump reads run.h5 with status step_limit" bash -c "h5dump -a /status '$T/ok/run.h5' | grep -q step_limit"
  check "format_version is 1" bash -c "h5dump -a /format_version '$T/ok/run.h5' | grep -q '(0): 1'"
fi
check "VTK file is XML PolyData" bash -c "head -c 200 '$T'/ok/vtk/0000_generate_particles.vtp | grep -q PolyData"

# A failing run: compaction cannot be stable in 100 steps.
"$SOLVE" run "$SCENE" --out "$T/fail" -q --set equilibrium.max_steps=100 > "$T/fail.log" 2>&1
rc=$?
check "failed run exits 1" test $rc -eq 1
check "failed run names the stage and the criterion" grep -q "compact: not stable after" "$T/fail.log"
check "failed run leaves no run.h5" test ! -e "$T/fail/run.h5"
check "failed run keeps run.failed.h5" test -f "$T/fail/run.failed.h5"
if command -v h5dump > /dev/null; then
  check "run.failed.h5 has status failed" bash -c "h5dump -a /status '$T/fail/run.failed.h5' | grep -q failed"
fi

check "docs/scenes.md holds the current key table" \
  bash -c "diff <('$SOLVE' keys --markdown) <(sed -n '/^| key |/,/^\$/p' '$SRC/docs/scenes.md' | sed '/^\$/d')"
check "keys --markdown lists every key" bash -c "'$SOLVE' keys --markdown | grep -q 'loading.max_axial_strain'"
# Plain keys is for a terminal: no table rows, and one block per key, each headed by its
# bare name, in the order of the Markdown table (which docs/scenes.md pins above).
"$SOLVE" keys > "$T/keys.txt"
check "keys exits 0" test $? -eq 0
check "plain keys is not Markdown" bash -c "! grep -qE '^\||\`' '$T/keys.txt'"
check "plain keys lists every key, in order" bash -c "diff <('$SOLVE' keys --markdown | sed -n 's/^| \`\([^\`]*\)\` |.*/\1/p') <(grep -E '^[a-z_.]+\$' '$T/keys.txt')"
check "plain keys gives each key its type, units, default, range and meaning" \
  test "$(grep -cE '^  (type|units|default|allowed|meaning) ' "$T/keys.txt")" -eq "$((5 * $(grep -cE '^[a-z_.]+$' "$T/keys.txt")))"

finish
