#!/bin/bash
# Compares engine-bench builds on this noisy host: per round each binary runs once (order
# rotated), each run the best of three 0.1 s repetitions of one benchmark; then per binary
# the median and minimum time and the median and quartiles of its ratio to the first binary
# within the rounds. Interleaving matters here: the host's speed moves by up to 2× from
# minute to minute, so only binaries measured in the same minutes compare.
#
#   bench/engine/interleave.sh ROUNDS BENCHMARK BIN...
#   e.g. bench/engine/interleave.sh 40 BM_Step/1 /tmp/old/pendular_engine_bench \
#        build/bench/pendular_engine_bench
#
# The benchmarks read PENDULAR_BENCH_STATE (dry) and PENDULAR_BENCH_WET_STATE with
# PENDULAR_BENCH_SUCTION (wet) as the engine bench does; set them before calling.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 ROUNDS BENCHMARK BIN..." >&2; exit 2; }
rounds=$1 bench=$2
shift 2
bins=("$@")
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "$0: ROUNDS must be a positive integer, got '$rounds'" >&2; exit 2; }
for b in "${bins[@]}"; do
  [ -x "$b" ] || { echo "$0: '$b' is not an executable engine bench" >&2; exit 2; }
done
one() { # best real time (µs) of three repetitions
  "$1" --benchmark_filter="^$bench/" --benchmark_min_time=0.1 --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=false 2>/dev/null |
    awk -v f="$bench/real_time" '$1 == f {print $2}' | sort -n | head -1
}
n=${#bins[@]}
for r in $(seq "$rounds"); do
  times=()
  for s in $(seq 0 $((n - 1))); do
    k=$(((s + r) % n))
    times[k]=$(one "${bins[k]}")
    [ -n "${times[k]}" ] || { echo "$0: ${bins[k]} printed no $bench time" >&2; exit 1; }
  done
  echo "${times[*]}"
done | python3 -c '
import statistics as s, sys
names = sys.argv[1:]
rows = [list(map(float, l.split())) for l in sys.stdin if l.strip()]
for k, name in enumerate(names):
    col = [r[k] for r in rows]
    ratio = sorted(r[k] / r[0] for r in rows)
    q = s.quantiles(ratio, n=4) if len(ratio) > 1 else ratio * 3
    print("%s: median %.0f us, min %.0f us; ratio to %s: median %.4f, quartiles %.4f-%.4f (%d rounds)"
          % (name, s.median(col), min(col), names[0], s.median(ratio), q[0], q[2], len(rows)))
' "${bins[@]}"
