# Shared by the study-layer tests: run Makefile.studies of the source tree against the
# test's build folder, on the tiny scale, and compare run files.
#   usage: source common.sh BUILD_DIR SOURCE_DIR
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
work=$(mktemp -d)
campaign() { # campaign RUNS_DIR [make arguments...]
  local runs=$1
  shift
  make -C "$src" -f Makefile.studies --no-print-directory BUILD="$build" SCALE=tiny RUNS="$runs" "$@"
}
fail() { echo "FAIL: $*" >&2; exit 1; }
# Same results: every dataset of the series, the snapshots and the suction path equal
# (attributes such as wall-clock times and paths legitimately differ).
same_results() { # same_results A/run.h5 B/run.h5
  local g
  for g in /series /snapshots /suction_path; do
    if h5ls "$1/$g" > /dev/null 2>&1 || h5ls "$2/$g" > /dev/null 2>&1; then
      h5diff -q "$1" "$2" "$g" "$g" || fail "$1 and $2 differ in $g"
    fi
  done
}
