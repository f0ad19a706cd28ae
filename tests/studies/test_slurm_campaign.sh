#!/usr/bin/env bash
# RUNNER=slurm for real: a one-node Slurm cluster on localhost (Debian's slurm-wlm and
# munge, scripts/slurm-local.sh) runs a tiny campaign, one srun job per run. Every run
# must finish through the scheduler (its job is in the controller's records) and give
# the same results as the same campaign run locally.
set -euo pipefail
source "$(dirname "$0")/common.sh" "$1" "$2"
cluster=$work/cluster
trap 'bash "$src/scripts/slurm-local.sh" stop "$cluster"; rm -rf "$work"' EXIT
eval "$(bash "$src/scripts/slurm-local.sh" start "$cluster")"
export SLURM_CONF

axes=(CONFINEMENTS="10" SUCTIONS="30")
campaign "$work/slurm" -j2 triaxial-runs swcc-runs RUNNER=slurm SLURM_TIME=00:10:00 "${axes[@]}" \
  > "$work/slurm.log" 2>&1 || { cat "$work/slurm.log" "$cluster"/log/*.log; fail "the campaign failed under Slurm"; }
campaign "$work/local" -j2 triaxial-runs swcc-runs "${axes[@]}" > "$work/local.log" 2>&1 ||
  { cat "$work/local.log"; fail "the local campaign failed"; }

runs=(sample triaxial/sigma3-10kPa_dry triaxial/sigma3-10kPa_suction-30kPa_wetting swcc/wetting swcc/drying)
for r in "${runs[@]}"; do
  [ -f "$work/slurm/$r/run.h5" ] || fail "$r did not finish under Slurm"
  same_results "$work/slurm/$r/run.h5" "$work/local/$r/run.h5"
done
# Each run went through the scheduler: one completed job per run, named after it.
jobs=$(scontrol show jobs --oneliner)
for r in "${runs[@]}"; do
  grep -q "JobName=pendular-${r//\//.} .*JobState=COMPLETED" <<< "$jobs" || fail "no completed Slurm job for $r"
done
echo "slurm: ${#runs[@]} runs through a local Slurm cluster, results equal the local runs"
