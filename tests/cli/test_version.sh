#!/usr/bin/env bash
# --version on every executable: exit 0 and one line naming the program, the code version
# (PROJECT_VERSION-`git describe --always --tags` of the source, as cmake/version.cmake
# records it, "-dirty" when the tree was), the build type and the instruction set (the
# -march value and whether AVX2 is compiled in, which `c++ -march=... -dM -E` says).
# Arguments: source dir, project version, build type, PENDULAR_ARCH, C++ compiler, then
# the executables.
set -u
SRC=$1 VERSION=$2 BUILD_TYPE=$3 ARCH=$4 CXX=$5
shift 5
source "$SRC/tests/support/checks.sh"

describe=$(git -C "$SRC" describe --always --tags 2> /dev/null) || describe=unknown
[ -n "$describe" ] || describe=unknown
if [ -n "$ARCH" ]; then march="-march=$ARCH"; else march="default -march"; fi
# What the compiler defines for that -march on this machine (native: the build host's).
if "$CXX" ${ARCH:+-march=$ARCH} -dM -E -x c++ /dev/null | grep -q '__AVX2__'; then
  simd="AVX2"
else
  simd="no AVX2"
fi
# The line as it must read, the code version's "-dirty" optional (a tree edited since the
# build is dirty now and was not then, or the other way round).
escape() { printf '%s' "$1" | sed 's/[][\.*^$+?(){}|/]/\\&/g'; }
for exe in "$@"; do
  name=$(basename "$exe")
  out=$("$exe" --version 2>&1)
  rc=$?
  check "$name --version exits 0" test $rc -eq 0
  check "$name --version prints one line" test "$(printf '%s\n' "$out" | wc -l)" -eq 1
  want="^$(escape "$name $VERSION-$describe")(-dirty)? $(escape "($BUILD_TYPE, $march, $simd)")\$"
  check "$name --version: '$out' matches '$want'" bash -c '[[ $1 =~ $2 ]]' _ "$out" "$want"
done

finish
