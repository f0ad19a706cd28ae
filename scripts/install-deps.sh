#!/usr/bin/env bash
# Installs the Debian 12 packages pendular needs, and only those that are missing.
# Usage: scripts/install-deps.sh [build|test|slurm|all]   (default: all)
#   build: compilers, CMake and the libraries the code links against
#   test:  build + what the test suite runs (h5dump/h5diff, and Slurm with munge for the
#          campaign-on-a-scheduler test)
#   slurm: Slurm and munge only (RUNNER=slurm on a machine that has no Slurm yet)
# As root it runs apt-get; otherwise it prints the exact apt-get line and stops.
set -euo pipefail
what=${1:-all}

build_pkgs=(g++ cmake make pkg-config git libeigen3-dev libhdf5-dev libvtk9-dev libcli11-dev libosmesa6-dev
            libgtest-dev libgmock-dev libbenchmark-dev)
slurm_pkgs=(slurm-wlm munge)
test_pkgs=(hdf5-tools "${slurm_pkgs[@]}")
case "$what" in
  build) pkgs=("${build_pkgs[@]}") ;;
  test | all) pkgs=("${build_pkgs[@]}" "${test_pkgs[@]}") ;;
  slurm) pkgs=("${slurm_pkgs[@]}") ;;
  *) echo "install-deps.sh: unknown set '$what': allowed: build, test, slurm, all" >&2; exit 2 ;;
esac

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

line="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: missing Debian packages; run as root:" >&2
  echo "  apt-get update && $line" >&2
  exit 1
fi
echo "install-deps.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get -o DPkg::Lock::Timeout=600 update -qq
apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
