#!/usr/bin/env bash
# The unit, stability and scene-fuzz tests under AddressSanitizer + UndefinedBehaviorSanitizer.
# Any finding fails the test that hit it: the build uses
# -fsanitize=address,undefined -fno-sanitize-recover=undefined (CMake option
# PENDULAR_SANITIZE), and ASan aborts on its first error.
#
#   scripts/test-sanitizers.sh [BUILD_DIR]      (or BUILD_SAN=DIR; default build-sanitize)
#
# Configures BUILD_DIR as its own build folder (RelWithDebInfo, no renderer, no
# benchmarks), builds only what those tests need and runs them through ctest
# (labels unit, stability, fuzz). JOBS (default 2) sets the build and ctest parallelism;
# the fuzz tests run at most PENDULAR_FUZZ_CASES cases (default 150 here: instrumented
# runs are slower) instead of their usual 3000 and 200.
set -euo pipefail
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-${BUILD_SAN:-build-sanitize}}
case $BUILD in /*) ;; *) BUILD=$SRC/$BUILD ;; esac
JOBS=${JOBS:-2}

start=$(date +%s)
cmake -S "$SRC" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPENDULAR_SANITIZE=ON \
  -DPENDULAR_BUILD_RENDER=OFF -DPENDULAR_BUILD_BENCH=OFF > "$BUILD.configure.log" 2>&1 || {
  cat "$BUILD.configure.log"
  exit 1
}
rm -f "$BUILD.configure.log"
cmake --build "$BUILD" -j "$JOBS" --target pendular_unit_tests pendular_stability_tests \
  pendular_scene_fuzz pendular-solve
built=$(date +%s)

# halt_on_error: the first report fails the process; detect_leaks=1: LeakSanitizer at exit
# (clean on 2026-12-14; the fuzz test's forked cases end with _exit and are not leak-checked,
# its --exec cases are). print_stacktrace: UBSan reports with a stack.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export PENDULAR_FUZZ_CASES=${PENDULAR_FUZZ_CASES:-150}
status=0
(cd "$BUILD" && ctest -L 'unit|stability|fuzz' -j "$JOBS" --output-on-failure) || status=$?
end=$(date +%s)
echo "test-sanitizers: build $((built - start)) s, tests $((end - built)) s, status $status"
exit $status
