#!/usr/bin/env bash
# Progress lines in run.log (output.progress_interval): written by a --quiet run without a
# terminal, one per stage report once the interval has passed, with the stage, the step,
# steps/s and an ETA; the triaxial ETA is a number that falls as ε1 approaches its end; an
# equilibrium's ETA is a number once its stress error has been seen over 3 reports, and a
# reason in words before. The small regression scene takes about 2 s.
set -u
SOLVE=$1
SRC=$2
SCENE=$SRC/tests/regression/small-triaxial.toml
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
source "$SRC/tests/support/checks.sh"

# An interval far below the time between two reports: every report after a stage's first
# (which starts the stage's clock) writes a line. stdin/stderr are not a terminal here.
"$SOLVE" run "$SCENE" --out "$T/tiny" -q --set output.progress_interval=1e-9 > "$T/tiny.out" 2>&1
check "run with a tiny progress interval exits 0" test $? -eq 0
LOG=$T/tiny/run.log
check "stderr holds no progress line (not a terminal)" bash -c "! grep -q 'steps/s' '$T/tiny.out'"

# Stages report every 20 stability checks (equilibrium.check_interval = 100, so 2000 steps
# from the stage start; the check that finds the state stable ends it before reporting) and
# triaxial every 500 steps of the step count. Expected lines = reports - 1 (the first one
# starts the stage's clock), from the stage's start step and step count in run.log.
stage_steps() { # stage name -> "start_step steps"
  local start n
  start=$(sed -n "s/.*stage [0-9]* '$1' starts at step \([0-9]*\)$/\1/p" "$LOG")
  n=$(sed -n "s/.*stage [0-9]* '$1' completed: \([0-9]*\) steps.*/\1/p" "$LOG")
  echo "$start $n"
}
read -r c0 cn <<< "$(stage_steps compact)"
read -r t0 tn <<< "$(stage_steps triaxial)"
expect_compact=$(((cn - 1) / 2000 - 1))
expect_triaxial=$(((t0 + tn) / 500 - t0 / 500 - 1))
got_compact=$(grep -c "progress: stage 'compact' " "$LOG")
got_triaxial=$(grep -c "progress: stage 'triaxial' " "$LOG")
check "compaction writes $expect_compact progress lines (got $got_compact)" \
  test "$got_compact" -eq "$expect_compact" -a "$expect_compact" -ge 5
check "triaxial writes $expect_triaxial progress lines (got $got_triaxial)" \
  test "$got_triaxial" -eq "$expect_triaxial" -a "$expect_triaxial" -ge 10
# Format: ISO time, stage, step, the stage's detail, steps/s, ETA (a number or a reason).
num='[0-9.e+-]+'
fmt="^[0-9T:-]+Z progress: stage '[a-z_]+' step [0-9]+, .+, $num steps/s, ETA( $num s|: [a-z 0-9,]+| \\?)\$"
check "every progress line has the documented format" \
  bash -c "! grep 'progress:' '$LOG' | grep -Evq \"$fmt\""
check "progress lines of a stage lie between its start and end lines" \
  bash -c "awk '/starts at step/ { s = \$4 } /progress: stage/ && \$4 != s { bad = 1 } END { exit bad }' '$LOG'"

# Triaxial ETA: t·(1 − f)/(f − f0), f = ε1/ε1_max, t and f0 since the stage's first report;
# at a steady step rate that is the time left, (1 − f)/(df/dt): from 0.9/(df/dt) at the
# first line (f ≈ 0.1) to 0.02/(df/dt) at the last (f ≈ 0.98), so the last is below a
# quarter of the first whatever the machine's speed (a rate varying 9-fold would be needed
# to break it); every value a finite number.
grep "progress: stage 'triaxial'" "$LOG" | sed -n 's/.*ETA \([0-9.e+-]*\) s$/\1/p' > "$T/eta"
check "every triaxial line has a numeric ETA" test "$(wc -l < "$T/eta")" -eq "$got_triaxial"
check "triaxial ETA is finite and falls (last < first/4)" \
  awk 'NR == 1 { f = $1 } { l = $1; if ($1 !~ /^[0-9.e+-]+$/) bad = 1 } END { exit !(NR > 1 && !bad && l < f / 4) }' "$T/eta"

# Compaction ETA: the stress error starts near 1 (walls not yet loaded) and decays toward
# the tolerance 0.01; the first line (one earlier report) says why there is no estimate,
# later ones, once the error has decreased over the window, hold a number.
grep "progress: stage 'compact'" "$LOG" > "$T/compact"
check "compaction line shows the stress error and the tolerance" \
  grep -Eq "stress error $num \\(tolerance 0.01\\)" "$T/compact"
check "first compaction line gives the reason for no ETA" \
  bash -c "head -1 '$T/compact' | grep -q 'ETA: stress error not yet measured over 3 reports'"
check "a later compaction line holds a numeric ETA" grep -Eq "ETA $num s\$" "$T/compact"

# The default interval (30 s) on a 2 s run writes none; 0 turns the lines off.
"$SOLVE" run "$SCENE" --out "$T/default" -q > /dev/null 2>&1
check "default interval: no progress line in a 2 s run" bash -c "! grep -q progress: '$T/default/run.log'"
"$SOLVE" run "$SCENE" --out "$T/off" -q --set output.progress_interval=0 --set engine.max_steps=3000 > /dev/null 2>&1
check "interval 0: no progress line" bash -c "! grep -q progress: '$T/off/run.log'"
check "negative interval refused with key, value and range" \
  refused "output.progress_interval" "'-1'" "[0, 86400]" -- "$SOLVE" run "$SCENE" --out "$T/neg" --set output.progress_interval=-1
finish
