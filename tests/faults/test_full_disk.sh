#!/usr/bin/env bash
# A full disk during a run (docs/file-formats.md, "A run's folder"): exit 1 with a message
# naming the file, never a crash; no final-named empty or truncated file (every .h5 opens
# with h5dump, every .vtp/.pvd is complete XML) and no .part left; run.failed.h5 only if
# complete. The disk: a 2 MB tmpfs filled to leave FREE kB, each FREE placing the failure
# at a different write (measured with this scene: 100 run.h5 at its first flush, 160 and
# 300 a run.h5 snapshot, 200 and 210 VTK particles and contacts, 220 run.pvd, 250 the
# state file). Without mount (not root), `ulimit -f` gives EFBIG instead, per file.
#   test_full_disk.sh SOLVE SRC
SOLVE=$1
SRC=$2
source "$SRC/tests/faults/lib.sh"
SCENE=$SRC/studies/scenes/tiny.toml
T=$(mktemp -d)
cleanup() {
  mountpoint -q "$T/disk" && umount "$T/disk"
  rm -rf "$T"
}
trap cleanup EXIT
mkdir "$T/disk"
# VTK on and a save_state stage: every kind of output is written. The whole run needs
# about 930 kB on disk.
run_args=(--quiet --set output.vtk=true
  --set 'stages=["generate","compact","save_state","friction","triaxial"]')

if mount -t tmpfs -o size=2m tmpfs "$T/disk" 2> /dev/null; then
  echo "# full disk: 2 MB tmpfs"
  for free in 100 160 200 210 220 250 300 600; do
    rm -rf "${T:?}"/disk/*
    dd if=/dev/zero of="$T/disk/filler" bs=1k count=$((2048 - free)) 2> /dev/null
    out=$("$SOLVE" run "$SCENE" --out "$T/disk/r" "${run_args[@]}" 2>&1)
    rc=$?
    check "$free kB free: exit 1" test $rc -eq 1
    check "$free kB free: message names a file and the reason" \
      grep -q "'$T/disk/r/[^']*'.*: No space left on device" <<< "$out"
    check "$free kB free: no final-named partial file" folder_intact "$T/disk/r"
    check "$free kB free: no .part left" no_part "$T/disk/r"
    check "$free kB free: no run.h5" test ! -e "$T/disk/r/run.h5"
    if [ -e "$T/disk/r/run.failed.h5" ]; then
      check "$free kB free: kept run.failed.h5 is said so" grep -q "recorded is in" <<< "$out"
    else
      check "$free kB free: missing run.failed.h5 is said so" grep -q "no run.failed.h5" <<< "$out"
    fi
  done
else
  echo "# full disk: mount not permitted; ulimit -f (EFBIG) instead"
  for kb in 20 60 120; do
    rm -rf "$T/r"
    out=$( (trap '' XFSZ; ulimit -f $kb; exec "$SOLVE" run "$SCENE" --out "$T/r" "${run_args[@]}") 2>&1)
    rc=$?
    check "file size limit $kb kB: exit 1" test $rc -eq 1
    check "file size limit $kb kB: no final-named partial file" folder_intact "$T/r"
    check "file size limit $kb kB: no .part left" no_part "$T/r"
  done
fi
finish
