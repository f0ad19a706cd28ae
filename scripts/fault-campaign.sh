#!/usr/bin/env bash
# The fault campaign: attacks a build of pendular the way a cluster, a full disk or a careless
# user does, many times, and checks that nothing is lost and nothing corrupt is left under a
# final name. Run by `make -f Makefile.studies faults`; its last result is in docs/reliability.md.
#
#   scripts/fault-campaign.sh BUILD OUT [KILLS] [DISK_SIZES_KB]
#
# BUILD: a build folder with pendular-solve, pendular-post and pendular-render. OUT: a folder
# of its own for the attempts (removed and made anew). KILLS: kill -9 attempts (default 40).
# DISK_SIZES_KB: tmpfs sizes for the full-disk attempts (default 64 kB to 4 MB in twelve steps,
# most of them below the 0.5 MB a whole run writes, so that every kind of write meets a full disk).
#
# Attempts and what each must end in:
#   kill     a tiny run with VTK killed by SIGKILL at a random moment, then run again in the
#            same folder: every final-named file left by the killed run is complete (HDF5
#            files open, VTK and pvd files end their XML), and the rerun completes with no
#            .part file, no run.failed.h5 and no VTK file that its run.pvd does not list
#   disk     the same run on a tmpfs of a given size: exit 0, or exit 1 with a message; never
#            a signal; every final-named file complete
#   clash    two runs started together into one folder: one completes, the other is refused
#            (exit 2) naming the folder; the finished run.h5 is complete
#   badfile  pendular-post and pendular-render given empty, random, truncated and directory
#            "run files", and pendular-solve given them as --from states: refused with exit 1
#            or 2 and a message naming the file; never a signal
# Needs root for the tmpfs mounts (the disk attempts are skipped, and say so, otherwise).
set -uo pipefail
BUILD=${1:?usage: fault-campaign.sh BUILD OUT [KILLS] [DISK_SIZES_KB]}
OUT=${2:?usage: fault-campaign.sh BUILD OUT [KILLS] [DISK_SIZES_KB]}
KILLS=${3:-40}
DISK_SIZES=${4:-64 128 192 256 320 384 448 512 640 768 1024 4096}
SRC=$(cd "$(dirname "$0")/.." && pwd)
SOLVE=$BUILD/solver/pendular-solve
POST=$BUILD/postproc/pendular-post
RENDER=$BUILD/render/pendular-render
SCENE=$SRC/studies/scenes/tiny.toml
for x in "$SOLVE" "$POST" "$RENDER"; do
  [ -x "$x" ] || { echo "fault-campaign: '$x' is not built: allowed: a BUILD folder with the three executables" >&2; exit 2; }
done
[[ "$KILLS" =~ ^[0-9]+$ ]] || { echo "fault-campaign: KILLS = '$KILLS': allowed: a whole number" >&2; exit 2; }
command -v h5dump > /dev/null || { echo "fault-campaign: needs h5dump (hdf5-tools)" >&2; exit 2; }

rm -rf "$OUT"
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
MOUNTS=()
cleanup() { for m in "${MOUNTS[@]}"; do umount "$m" 2> /dev/null; done; }
trap cleanup EXIT

# A run with every kind of output: series, snapshots, VTK, pvd and a state file.
RUN_ARGS=(--set output.vtk=true --set 'stages=["generate", "compact", "friction", "save_state", "triaxial"]'
  --set loading.max_axial_strain=0.03 --quiet)

declare -A tally
attempts=0
violations=0
note() { echo "$*" >> "$OUT/violations.txt"; violations=$((violations + 1)); }
count() { tally[$1]=$((${tally[$1]:-0} + 1)); }

# What "complete" means is the fault tests' own (tests/faults/lib.sh): every .h5 opens with
# h5dump, every .vtp and .pvd ends its XML. A finished run.h5 also has a finished status.
source "$SRC/tests/faults/lib.sh"
check_outputs() {
  local dir=$1 bad=0
  folder_intact "$dir" || bad=1
  if [ -f "$dir/run.h5" ]; then
    h5dump -a /status "$dir/run.h5" 2> /dev/null | grep -qE '"(completed|step_limit)"' ||
      { echo "run.h5 without a finished status in $dir"; bad=1; }
  fi
  return $bad
}

# How long a whole run takes here, to spread the kill moments over it.
t0=$(date +%s%N)
"$SOLVE" run "$SCENE" --out "$OUT/reference" "${RUN_ARGS[@]}" > "$OUT/reference.log" 2>&1 ||
  { echo "fault-campaign: the reference run failed (see $OUT/reference.log)" >&2; exit 1; }
run_ms=$((($(date +%s%N) - t0) / 1000000))
echo "fault-campaign: a whole run takes ${run_ms} ms here; $KILLS kills spread over it"

# ---- kill ----
for ((i = 0; i < KILLS; i++)); do
  d=$OUT/kill/$i
  mkdir -p "$d"
  delay_ms=$((RANDOM * run_ms / 32768))
  "$SOLVE" run "$SCENE" --out "$d" "${RUN_ARGS[@]}" > "$d.log" 2>&1 &
  pid=$!
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  kill -9 "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  rc=$?
  attempts=$((attempts + 1))
  if msg=$(check_outputs "$d"); then :; else note "kill $i at ${delay_ms} ms: $msg"; fi
  [ $rc -eq 137 ] && count "kill: killed" || count "kill: finished before the signal (exit $rc)"
  # The rerun in the same folder must complete and leave nothing stale.
  if "$SOLVE" run "$SCENE" --out "$d" "${RUN_ARGS[@]}" > "$d.rerun.log" 2>&1; then
    if ! msg=$(check_outputs "$d"); then note "kill $i rerun: $msg"; fi
    if [ -n "$(find "$d" -name '*.part')" ]; then note "kill $i rerun left .part files"; fi
    if [ -e "$d/run.failed.h5" ]; then note "kill $i rerun left a stale run.failed.h5"; fi
    for f in "$d"/vtk/*.vtp; do
      [ -e "$f" ] || continue
      grep -qF "file=\"vtk/$(basename "$f")\"" "$d/run.pvd" || note "kill $i rerun left a stale $f beside its own"
    done
    count "kill: rerun completed"
  else
    note "kill $i: the rerun failed (exit $?, $d.rerun.log)"
  fi
done

# ---- disk ----
if [ "$(id -u)" -eq 0 ]; then
  for kb in $DISK_SIZES; do
    m=$OUT/disk/$kb
    mkdir -p "$m"
    if ! mount -t tmpfs -o "size=${kb}k" tmpfs "$m" 2> /dev/null; then
      count "disk: skipped (mount refused)"
      continue
    fi
    MOUNTS+=("$m")
    "$SOLVE" run "$SCENE" --out "$m/run" "${RUN_ARGS[@]}" > "$OUT/disk-$kb.log" 2>&1
    rc=$?
    attempts=$((attempts + 1))
    case $rc in
      0) count "disk: completed" ;;
      1) grep -q . "$OUT/disk-$kb.log" && count "disk: exit 1 with a message" ||
           note "disk ${kb} kB: exit 1 without a message" ;;
      *) note "disk ${kb} kB: exit $rc ($OUT/disk-$kb.log)" ;;
    esac
    if ! msg=$(check_outputs "$m/run"); then note "disk ${kb} kB: $msg"; fi
    umount "$m" && unset 'MOUNTS[-1]'
  done
else
  count "disk: skipped (not root)"
fi

# ---- clash ----
for ((i = 0; i < 8; i++)); do
  d=$OUT/clash/$i
  "$SOLVE" run "$SCENE" --out "$d" "${RUN_ARGS[@]}" > "$OUT/clash-$i-a.log" 2>&1 &
  a=$!
  "$SOLVE" run "$SCENE" --out "$d" "${RUN_ARGS[@]}" > "$OUT/clash-$i-b.log" 2>&1 &
  b=$!
  wait $a; ra=$?
  wait $b; rb=$?
  attempts=$((attempts + 1))
  codes=$(printf '%s\n' $ra $rb | sort | tr '\n' ' ')
  if [ "$codes" = "0 2 " ]; then
    count "clash: one completed, one refused"
  elif [ "$codes" = "0 0 " ]; then
    count "clash: both completed one after the other" # the second started after the first ended
  else
    note "clash $i: exits $ra and $rb"
  fi
  if ! msg=$(check_outputs "$d"); then note "clash $i: $msg"; fi
done

# ---- badfile ----
B=$OUT/badfiles
mkdir -p "$B/directory.h5"
: > "$B/empty.h5"
head -c 65536 /dev/urandom > "$B/random.h5"
head -c $(($(stat -c %s "$OUT/reference/run.h5") / 2)) "$OUT/reference/run.h5" > "$B/truncated.h5"
head -c $(($(stat -c %s "$OUT/reference/state.h5") / 2)) "$OUT/reference/state.h5" > "$B/truncated-state.h5"
post_summary() { "$POST" summary "$1"; }
render_curves() { "$RENDER" curves "$1" --x eps1 --y q --out "$B/out.png"; }
solve_from() { "$SOLVE" run "$SCENE" --out "$B/from-$(basename "$1")" --quiet --set 'stages=["triaxial"]' --from "$1"; }
for f in "$B"/*.h5; do
  name=$(basename "$f")
  for tool in post_summary render_curves solve_from; do
    out=$($tool "$f" 2>&1)
    rc=$?
    attempts=$((attempts + 1))
    if [ $rc -eq 1 ] || [ $rc -eq 2 ]; then
      [[ "$out" == *"$name"* ]] && count "badfile: refused naming the file" ||
        note "badfile $name to $tool: exit $rc without naming the file: $out"
    else
      note "badfile $name to $tool: exit $rc: $out"
    fi
  done
done

{
  echo "| outcome | attempts |"
  echo "|---|---|"
  for k in "${!tally[@]}"; do echo "| $k | ${tally[$k]} |"; done | sort
  echo
  echo "$attempts attempts, $violations violations (a violation: a final-named file incomplete or corrupt, a crash, a rerun that failed, a refusal without a message)."
} | tee "$OUT/summary.md"
[ $violations -eq 0 ] || { echo "fault-campaign: violations:" >&2; cat "$OUT/violations.txt" >&2; exit 1; }
