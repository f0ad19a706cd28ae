#!/usr/bin/env bash
# Hostile campaign variables (docs/studies.md, "Campaign variables: what is allowed").
# Values that a shell or Make would evaluate (backticks, $(...), $(shell ...), quotes)
# never run: a canary file they would create stays absent. A number, name or path holding them is refused
# before any work, by a message naming the variable and its value; a free-form word
# (TRIAXIAL_SET, RUNNER, SLURM_FLAGS) reaches its command as written, one argument.
# RUNS and BUILD with a space, and RUNS in the source tree, are refused. `clean` removes
# the campaign folders of a RUNS that the layer made, and nothing else.
# Scenes only (`*-scenes`) or dry runs (-n) except where a value reaches a run's command.
set -euo pipefail
source "$(dirname "$0")/common.sh" "$1" "$2"
trap 'rm -rf "$work"' EXIT
canary=$work/canary
failures=0
bad() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# The accuracy study's axes cut down: every invocation reads accuracy.mk, whose default
# axes cost about a second of awk calls. A variable under test, given later, wins.
lean=(ACCURACY_STATES=dry ACCURACY_SIZES= ACCURACY_SAFETY= ACCURACY_INERTIAL= ACCURACY_FLOOR=
  ACCURACY_CONFINEMENTS= ACCURACY_DAMPING= ACCURACY_SKIN= CONFINEMENTS=5 SUCTIONS=)
# Without spaces (bash's brace expansion makes `touch CANARY` of {touch,CANARY}), so that
# each is one word for Make, as a key=value override must be.
backtick="1\`{touch,$canary}\`"
quote="1';{touch,$canary};'"
every=("$backtick" "1\$\$({touch,$canary})" "1\$(shell touch $canary)" "$quote"
  "1\";{touch,$canary};\"")

n=0
try() { # try TARGET VARIABLE VALUE [make arguments...]: sets out, runs; 0 if make succeeded
  local target=$1 var=$2 value=$3
  shift 3
  runs=$work/runs$((n += 1))
  out=$work/out$n
  rm -f "$canary"
  campaign "$runs" "${lean[@]}" "$@" "$target" "$var=$value" > "$out" 2>&1
}
# refused TARGET VARIABLE VALUE [make arguments...]: Make refuses VALUE, naming it, and
# nothing is made.
refused() {
  if try "$@"; then bad "$2='$3' accepted by $1"; fi
  [ ! -e "$canary" ] || bad "$2='$3' ran its payload ($1)"
  grep -qF -- "$2='$3' is refused: " "$out" || bad "$2='$3': no refusal naming it: $(tail -n 2 "$out")"
  [ ! -e "$runs" ] || bad "$2='$3': refused, yet $runs was made"
}
# literal TARGET VARIABLE VALUE PAYLOAD [make arguments...]: Make lets VALUE through and
# the command it reaches refuses it, quoting PAYLOAD as written.
literal() {
  local payload=$4
  if try "$1" "$2" "$3" "${@:5}"; then bad "$2='$3' accepted by $1"; fi
  [ ! -e "$canary" ] || bad "$2='$3' ran its payload ($1)"
  ! grep -qF -- "$2='$3' is refused" "$out" || bad "$2='$3' refused by Make: it is a legal word"
  grep -qF -- "$payload" "$out" || bad "$2='$3': '$payload' did not reach the command as written: $(tail -n 2 "$out")"
}

# Numbers: each payload in the triaxial axes; one or two in the others.
for p in "${every[@]}"; do
  refused triaxial-scenes CONFINEMENTS "$p"
  refused triaxial-scenes SUCTIONS "$p" CONFINEMENTS=5
done
for p in "$backtick" "$quote"; do
  refused swcc-scenes SWCC_HIGH "$p"
  refused swcc-scenes SWCC_LEVELS "$p"
  refused hysteresis-scenes HYSTERESIS_SUCTION "$p"
  refused sample-runs THREADS "$p"
done
# The accuracy study computes rates with awk while Make reads it: a quote would end the
# awk program and start a shell command.
refused status ACCURACY_INERTIAL "$quote" -n
refused status ACCURACY_CONFINEMENT "$quote" -n
for v in JOBS SCALE SLURM_TIME ACCURACY_STATES ACCURACY_MODELS; do refused status "$v" "$backtick" -n; done
# Malformed numbers: the grammar, not only the characters.
refused status CONFINEMENTS abc -n
refused status THREADS 0 -n
refused status SWCC_HIGH 1.2.3 -n
refused status ACCURACY_SAFETY "0.1 1e-" -n

# Free-form key=value overrides reach the solver as one argument each: the solver
# refuses the value and quotes it back whole; a '$' is refused by Make itself.
for p in "${every[@]}"; do
  case $p in
  *'$'*) refused triaxial-scenes TRIAXIAL_SET "loading.max_axial_strain=0.05$p" ;;
  *) literal triaxial-scenes TRIAXIAL_SET "loading.max_axial_strain=0.05$p" "0.05$p" ;;
  esac
done
refused triaxial-scenes TRIAXIAL_SET "not-a-key=1"
# A quote in an accepted value reaches the scene: a TOML literal string.
try triaxial-scenes TRIAXIAL_SET "output.state_file='st.h5'" || bad "TRIAXIAL_SET with a TOML literal string refused: $(tail -n 2 "$out")"
grep -qx 'state_file = "st.h5"' "$runs/triaxial/sigma3-5kPa_dry/scene.toml" 2> /dev/null ||
  bad "TRIAXIAL_SET=output.state_file='st.h5' did not reach the scene as written"
# Legitimate axes still work: decimal kPa values become the runs' keys.
try triaxial-scenes CONFINEMENTS "5 2.5" SUCTIONS=30 || bad "CONFINEMENTS='5 2.5' refused: $(tail -n 2 "$out")"
grep -qx 'confinement = 2500' "$runs/triaxial/sigma3-2.5kPa_suction-30kPa_wetting/scene.toml" 2> /dev/null ||
  bad "CONFINEMENTS=2.5 did not give a run at 2500 Pa"
# A command prefix: words, each one argument (a ';' is part of an argument: no command).
try sample-runs RUNNER "env;{touch,$canary};" && bad "RUNNER='env;{touch,...};' succeeded"
[ ! -e "$canary" ] || bad "RUNNER ran its payload"
try sample-runs RUNNER "nice -n 5" -n || bad "RUNNER='nice -n 5' refused: $(tail -n 2 "$out")"
grep -qF "'nice' '-n' '5' " "$out" || bad "RUNNER='nice -n 5' is not passed as three words"
try sample-runs SLURM_FLAGS "--comment=a;touch $canary" RUNNER=slurm -n || bad "SLURM_FLAGS refused"
grep -qF "'--comment=a;touch' '$canary'" "$out" || bad "SLURM_FLAGS words are not quoted: $(grep srun "$out")"

# RUNS and BUILD with a space: refused, nothing written (the issue's case: RUNS='X/My Runs'
# made and then cleaned X/My and wrote Runs/ into the source tree).
mkdir -p "$work/My" "$work/My Runs"
touch "$work/My/keep" "$work/My Runs/keep"
for t in clean triaxial-scenes; do
  refused "$t" RUNS "$work/My Runs"
  [ -f "$work/My/keep" ] && [ -f "$work/My Runs/keep" ] || bad "RUNS='$work/My Runs' $t removed a file"
  [ "$(ls -A "$work/My")" = keep ] || bad "RUNS='$work/My Runs' $t wrote into $work/My"
  [ ! -e "$src/Runs" ] || bad "RUNS='$work/My Runs' $t wrote Runs/ into the source tree"
done
refused status BUILD "$work/b x" -n
# RUNS in the source tree: its root, a folder above it, a tracked folder, .git.
for r in . .. / "$src" solver solver/runs docs/x .git/runs; do refused clean RUNS "$r" -n; done

# clean: only what the layer made. A RUNS it made (marked), with a file of the user's in
# it and a folder beside it: the campaign folders go, the file and the folder stay.
made=$work/made
campaign "$made" "${lean[@]}" triaxial-scenes > "$work/made.log" 2>&1 || bad "triaxial-scenes failed: $(tail -n 2 "$work/made.log")"
[ -f "$made/triaxial/sigma3-5kPa_dry/scene.toml" ] || bad "triaxial-scenes wrote no scene"
touch "$made/notes.txt"
mkdir -p "$work/made-beside" && touch "$work/made-beside/keep"
campaign "$made" clean > "$work/clean.log" 2>&1 || bad "clean of a marked RUNS failed: $(tail -n 2 "$work/clean.log")"
[ ! -e "$made/triaxial" ] || bad "clean left the triaxial folder"
[ -f "$made/notes.txt" ] || bad "clean removed a file the layer did not make"
[ -f "$work/made-beside/keep" ] || bad "clean removed a folder beside RUNS"
rm -f "$made/notes.txt"
campaign "$made" "${lean[@]}" triaxial-scenes > /dev/null 2>&1 && campaign "$made" clean > /dev/null 2>&1 &&
  [ ! -e "$made" ] || bad "clean of a RUNS holding only campaign folders did not remove it"
# A folder the layer did not make: clean refuses it, and no campaign runs in it.
mkdir -p "$work/mine" && touch "$work/mine/keep"
campaign "$work/mine" clean > "$out" 2>&1 && bad "clean of a folder without the marker succeeded"
[ -f "$work/mine/keep" ] || bad "clean removed a folder the layer did not make"
campaign "$work/mine" "${lean[@]}" triaxial-scenes > "$out" 2>&1 && bad "a campaign ran in a foreign folder"
[ "$(ls -A "$work/mine")" = keep ] || bad "a campaign wrote into a foreign folder: $(ls -A "$work/mine")"
grep -qF "RUNS='$work/mine' is refused" "$out" || bad "no refusal naming RUNS for a foreign folder: $(tail -n 2 "$out")"

[ "$failures" -eq 0 ] || fail "$failures check(s) failed"
echo "hostile variables: $n invocations, no payload ran, every value refused or passed as written"
