#!/usr/bin/env bash
# The process contract for a physically impossible run (docs/physics.md, "Failure
# detection"): `pendular-solve run` of the tiny scene compacted at 100 MPa with E = 50 MPa
# exits 1 (not 0 as before the checks, nor a crash: 134/139), says on stderr which quantity
# broke and its limit, and leaves run.failed.h5 and no run.h5.
set -u
SOLVE=$1
SRC=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
out=$("$SOLVE" run "$SRC/studies/scenes/tiny.toml" --out "$T/run" --quiet \
  --set loading.confinement=1e8 --set compaction.stress=1e8 --set output.vtk=false 2>&1)
rc=$?
fail() { echo "FAIL - $1"; echo "$out"; exit 1; }
[ $rc -eq 1 ] || fail "exit $rc, expected 1"
[[ "$out" == *"physically impossible state at step "*"overlap: particles "*"allowed: overlaps up to 50%"* ]] ||
  fail "stderr does not name the overlap and its limit"
[ -f "$T/run/run.failed.h5" ] || fail "no run.failed.h5"
[ ! -e "$T/run/run.h5" ] || fail "a run.h5 was left"
echo "ok   - impossible compaction: exit 1, overlap named, run.failed.h5 only"
