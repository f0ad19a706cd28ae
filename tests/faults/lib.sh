# Shared by the fault tests (sourced): check() and finish() (tests/support/checks.sh), and what "nothing lost, nothing corrupt"
# means for a run folder. Needs h5dump (hdf5-tools).
set -u
source "$(dirname "${BASH_SOURCE[0]}")/../support/checks.sh"

# Every final-named file in run folder $1 is complete: each .h5 opens with h5dump (HDF5
# writes its superblock and metadata last, so a cut-short file does not), each .vtp/.pvd
# ends with the closing tag of its XML, none is empty. Prints the culprits.
folder_intact() {
  local dir=$1 bad=0 f
  while IFS= read -r -d '' f; do
    case $f in
    *.h5) h5dump -H "$f" > /dev/null 2>&1 || { echo "  unreadable: $f"; bad=1; } ;;
    *.vtp | *.pvd)
      [ -s "$f" ] && tail -c 64 "$f" | grep -q '</VTKFile>' || { echo "  incomplete: $f"; bad=1; } ;;
    esac
  done < <(find "$dir" -type f \( -name '*.h5' -o -name '*.vtp' -o -name '*.pvd' \) -print0)
  return $bad
}

# No .part file anywhere under $1.
no_part() {
  local left
  left=$(find "$1" -name '*.part')
  [ -z "$left" ] || { echo "  left: $left"; return 1; }
}

# Exit status $1 is a controlled one: 0, 1 or 2, not a crash (134 abort, 139 segfault).
controlled() { [ "$1" -le 2 ] || { echo "  exit $1"; return 1; }; }

# Every vtk/*.vtp of run folder $1 is indexed by its run.pvd (none from an earlier run).
vtk_indexed() {
  local f bad=0
  for f in "$1"/vtk/*.vtp; do
    [ -e "$f" ] || continue
    grep -q "file=\"vtk/$(basename "$f")\"" "$1/run.pvd" || { echo "  not in run.pvd: $f"; bad=1; }
  done
  return $bad
}
