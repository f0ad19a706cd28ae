#!/usr/bin/env bash
# Peer benchmark: throughput of the drained triaxial stage, pendular vs YADE 2023.02,
# same packing, same physics, 1 and 2 threads.
#
# usage: bench/peer/peer_triaxial.sh STATE.h5 [STEPS]
#
#   STATE.h5  compacted packing written by pendular (group /state; see README.md)
#   STEPS     timed steps per run (default 2000)
#
# Environment:
#   BUILD        pendular build directory (default: build); binary $BUILD/solver/pendular-solve
#   SCENE        pendular scene (default: bench/peer/triaxial-bench.toml)
#   CONFINEMENT  sigma3, Pa        (default: loading.confinement of SCENE, else 10000)
#   STRAIN_RATE  axial rate, 1/s   (default: loading.strain_rate of SCENE, else 1.0)
#   SKIN         pendular's Verlet skin, for YADE: > 0 metres, < 0 multiple of the smallest
#                radius (default: -engine.skin_ratio of SCENE, else -0.3, pendular's default);
#                YADE gets verletDist = PEER_VERLET_FACTOR (default 0.5) x skin, see README.md
#   YADE         yade executable (default: yade)
#   PEER_WARMUP  untimed YADE warm-up steps (default 100)
#   REPEATS      rounds (default 2)
#   BASELINE     another pendular build directory (e.g. of an older commit): each round runs
#                it too, just before pendular, and the summary adds pendular/baseline and
#                baseline/YADE. The host's speed moves from hour to hour and not by the same
#                factor for both codes; a baseline whose ratio to YADE was measured on a
#                quiet host carries that ratio over to a busy one.
#
# Order: for each round, for threads in 1 2: pendular, then YADE (2 x 2 x 2 = 8 runs),
# so that drifts in machine load hit both codes alike. Each (code, threads) keeps the best
# of its rounds (highest particle-steps/s); all runs are printed, and the ratios are also
# given within each round (median and range over the rounds).
# Particle-steps/s = N * steps / wall_seconds, N from STATE.h5 (walls not counted).
# Exit status: 0 all runs done; 2 usage/input error; 3 pendular not built (YADE still run,
# no ratios); 4 a run failed.
set -u -o pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
die() { echo "peer_triaxial: $*" >&2; exit 2; }

[ $# -ge 1 ] && [ $# -le 2 ] || die "usage: $0 STATE.h5 [STEPS]"
state=$1
steps=${2:-2000}
[ -f "$state" ] || die "no such state file: $state"
case $steps in ''|*[!0-9]*) die "STEPS must be a positive integer, got '$steps'";; esac
[ "$steps" -gt 0 ] || die "STEPS must be > 0"
state=$(cd "$(dirname "$state")" && pwd)/$(basename "$state")

BUILD=${BUILD:-build}
SCENE=${SCENE:-$here/triaxial-bench.toml}
YADE=${YADE:-yade}
REPEATS=${REPEATS:-2}
solver=$BUILD/solver/pendular-solve

# a python with h5py (Debian's python3-h5py lives in /usr/bin/python3)
PY=
for c in /usr/bin/python3 python3; do
    if command -v "$c" >/dev/null 2>&1 && "$c" -c 'import h5py' 2>/dev/null; then PY=$c; break; fi
done
[ -n "$PY" ] || die "need a python3 with h5py (apt-get install python3-h5py)"

# scene values for YADE (env overrides the scene, the scene overrides the defaults)
read -r scene_conf scene_rate scene_skin < <("$PY" - "$SCENE" <<'EOF'
import sys
try:
    import tomllib
    with open(sys.argv[1], "rb") as f:
        d = tomllib.load(f)
    lo, en = d.get("loading", {}), d.get("engine", {})
    print(lo.get("confinement", "-"), lo.get("strain_rate", "-"), en.get("skin_ratio", "-"))
except Exception:
    print("- - -")
EOF
)
[ "${scene_conf:--}" = - ] && scene_conf=10000
[ "${scene_rate:--}" = - ] && scene_rate=1.0
[ "${scene_skin:--}" = - ] && scene_skin=0.3
CONFINEMENT=${CONFINEMENT:-$scene_conf}
STRAIN_RATE=${STRAIN_RATE:-$scene_rate}
SKIN=${SKIN:--$scene_skin}

read -r N step0 state_dt < <("$PY" -c '
import h5py, sys
g = h5py.File(sys.argv[1], "r")["state"]
print(g["radius"].shape[0], int(g.attrs["step"]), repr(float(g.attrs["timestep"])))' "$state") \
    || die "cannot read /state (radius, step, timestep) from $state"
[ -n "${N:-}" ] || die "cannot read /state (radius, step, timestep) from $state"
# engine.max_steps counts the run's own steps. A BASELINE build from before that (its
# max_steps was the absolute step number, which a restart carries over) needs the state's
# step added: BASELINE_MAX_STEPS, by default state step + steps; set it to the plain
# step count for a newer baseline.
BASELINE_MAX_STEPS=${BASELINE_MAX_STEPS:-$((step0 + steps))}
[[ "$BASELINE_MAX_STEPS" =~ ^[0-9]+$ ]] || die "BASELINE_MAX_STEPS='$BASELINE_MAX_STEPS': allowed: a whole number of steps"
# YADE uses the time step pendular used (run.h5 /timestep, read after each pendular run);
# until then (or without pendular) the state's.
export PEER_DT=${PEER_DT:-$state_dt}

have_pendular=1
if [ ! -x "$solver" ]; then
    have_pendular=0
    echo "peer_triaxial: pendular is not built: no executable $solver" >&2
    echo "peer_triaxial:   build it first (cmake -S . -B $BUILD && cmake --build $BUILD), or set BUILD=<dir>;" >&2
    echo "peer_triaxial:   running the YADE side only, no ratios." >&2
fi
baseline=
if [ -n "${BASELINE:-}" ]; then
    baseline=$BASELINE/solver/pendular-solve
    [ -x "$baseline" ] || die "BASELINE=$BASELINE has no executable solver/pendular-solve"
fi
if ! command -v "$YADE" >/dev/null 2>&1; then
    die "YADE not found ('$YADE'); install it: DEBIAN_FRONTEND=noninteractive apt-get install -y yade"
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/peer_triaxial.XXXXXX") || die "mktemp failed"
trap 'rm -rf "$work"' EXIT
results=$work/results.tsv
: >"$results"
failed=0

echo "peer_triaxial: $(date -u +%FT%TZ) host=$(hostname) cores=$(nproc) load=$(cut -d' ' -f1-3 /proc/loadavg)"
echo "peer_triaxial: state=$state N=$N state_step=$step0 dt=$state_dt steps=$steps confinement=$CONFINEMENT Pa strain_rate=$STRAIN_RATE 1/s skin=$SKIN verlet_factor=${PEER_VERLET_FACTOR:-0.5}"
load1=$(cut -d' ' -f1 /proc/loadavg)
if awk -v l="$load1" 'BEGIN{exit !(l > 0.5)}'; then
    echo "peer_triaxial: warning: load average $load1 > 0.5, the machine is busy; numbers will be low and noisy" >&2
fi

# measured LOGFILE CMD...: run CMD (stdout+stderr to LOGFILE), write to LOGFILE.other the CPU
# seconds the REST of the machine used meanwhile (/proc/stat minus CMD's own CPU time) and
# CMD's wall time; returns CMD's exit status.
measured() {
    local log=$1; shift
    "$PY" - "$log" "$@" <<'EOF'
import os, resource, subprocess, sys, time
def busy():
    try:
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
        return (sum(v) - v[3] - (v[4] if len(v) > 4 else 0)) / float(os.sysconf("SC_CLK_TCK"))
    except (OSError, ValueError, IndexError):
        return float("nan")
log = sys.argv[1]
b0, t0 = busy(), time.perf_counter()
with open(log, "w") as f:
    rc = subprocess.call(sys.argv[2:], stdout=f, stderr=subprocess.STDOUT)
wall = time.perf_counter() - t0
r = resource.getrusage(resource.RUSAGE_CHILDREN)
with open(log + ".other", "w") as f:
    f.write("%.3f %.3f\n" % (busy() - b0 - (r.ru_utime + r.ru_stime), wall))
sys.exit(rc)
EOF
}

other_pct() { # LOGFILE -> CPU used by other processes during the run, in % of one core
    awk '{ if ($2 > 0) printf "%.1f", 100 * $1 / $2; else print "nan" }' "$1.other" 2>/dev/null || echo nan
}

run_pendular() { # threads round [executable label]
    local t=$1 r=$2 bin=${3:-$solver} label=${4:-pendular}
    local out=$work/${label}_t$1_r$2
    mkdir -p "$out"
    if ! measured "$out.log" "$bin" run "$SCENE" --from "$state" --out "$out" --threads "$t" --quiet \
            --set engine.max_steps="$([ "$bin" = "$solver" ] && echo "$steps" || echo "$BASELINE_MAX_STEPS")"; then
        echo "peer_triaxial: $label failed (threads=$t round=$r); log:" >&2
        tail -n 20 "$out.log" >&2
        failed=1; return
    fi
    "$PY" - "$out/run.h5" "$N" "$t" "$r" "$(other_pct "$out.log")" "$label" >>"$results" <<'EOF' || { echo "peer_triaxial: cannot read $out/run.h5" >&2; failed=1; }
import sys, h5py
path, n, t, r, other = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
label = sys.argv[6]
with h5py.File(path, "r") as f:
    names = [k for k in f["stages"].keys() if k.endswith("_triaxial")]
    if not names:
        sys.exit("no /stages/<k>_triaxial group in " + path)
    # the last stage group: highest <k>
    order = lambda k: (int(k.split("_", 1)[0]) if k.split("_", 1)[0].isdigit() else -1, k)
    g = f["stages"][max(names, key=order)]
    if "particles" in f.attrs and int(f.attrs["particles"]) != n:
        sys.stderr.write("peer_triaxial: warning: run.h5 says particles=%d, STATE.h5 has %d; using %d\n"
                         % (int(f.attrs["particles"]), n, n))
    steps, wall = int(g.attrs["steps"]), float(g.attrs["wall_seconds"])
    thr = int(g.attrs["threads"]) if "threads" in g.attrs else t
    dt = float(f.attrs["timestep"]) if "timestep" in f.attrs else float("nan")
with open(path + ".dt", "w") as fdt:
    fdt.write(repr(dt) + "\n")
if thr != t:
    sys.stderr.write("peer_triaxial: warning: pendular reports threads=%d, asked %d\n" % (thr, t))
print("%s\t%d\t%d\t%d\t%d\t%.6f\t%.6g\t-\t-\t%s" % (label, thr, r, n, steps, wall, n * steps / wall, other))
EOF
    local dt got
    dt=$(cat "$out/run.h5.dt" 2>/dev/null || echo nan)
    if [ "$dt" != nan ] && [ "$dt" != "$PEER_DT" ]; then
        echo "peer_triaxial: pendular ran with dt=$dt s (state: $state_dt s); YADE uses the same" >&2
        PEER_DT=$dt
    fi
    got=$(tail -n 1 "$results" | cut -f5)
    [ "$got" = "$steps" ] || echo "peer_triaxial: warning: pendular ran $got triaxial steps, asked $steps" >&2
}

run_yade() { # threads round
    local t=$1 r=$2 log=$work/yade_t$1_r$2.log line
    if ! PEER_WARMUP=${PEER_WARMUP:-100} measured "$log" "$YADE" -n -j "$t" -x "$here/yade_triaxial_steprate.py" \
            "$state" "$steps" "$STRAIN_RATE" "$CONFINEMENT" "$SKIN"; then
        echo "peer_triaxial: YADE failed (threads=$t round=$r); log:" >&2
        tail -n 20 "$log" >&2
        failed=1; return
    fi
    line=$(grep -m1 '^{"code": "yade"' "$log") || { echo "peer_triaxial: no JSON line in YADE output ($log)" >&2; tail -n 20 "$log" >&2; failed=1; return; }
    "$PY" - "$line" "$r" "$(other_pct "$log")" >>"$results" <<'EOF'
import sys, json
d, r, other = json.loads(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
print("yade\t%d\t%d\t%d\t%d\t%.6f\t%.6g\t%.6g\t%.6g\t%s" % (d["threads"], r, d["particles"], d["steps"],
      d["wall_seconds"], d["particle_steps_per_second"], d["sigma_axial"], d["sigma_lateral"], other))
EOF
}

for r in $(seq 1 "$REPEATS"); do
    for t in 1 2; do
        if [ -n "$baseline" ]; then
            echo "peer_triaxial: round $r/$REPEATS threads=$t: baseline ..." >&2
            run_pendular "$t" "$r" "$baseline" baseline
        fi
        if [ $have_pendular = 1 ]; then
            echo "peer_triaxial: round $r/$REPEATS threads=$t: pendular ..." >&2
            run_pendular "$t" "$r"
        fi
        echo "peer_triaxial: round $r/$REPEATS threads=$t: yade ..." >&2
        run_yade "$t" "$r"
    done
done

"$PY" - "$results" "$have_pendular" "$here" <<'EOF'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
have_pendular = sys.argv[2] == "1"
print()
print("%-9s %7s %5s %7s %7s %10s %14s %12s %12s %8s" % ("code", "threads", "round", "N", "steps",
      "wall_s", "psteps/s", "sigma_ax_Pa", "sigma_lat_Pa", "others%"))
best = {}
by_round = {}  # (code, threads, round) -> particle-steps/s
busy = False
for code, t, r, n, s, w, ps, sa, sl, other in rows:
    by_round[(code, int(t), int(r))] = float(ps)
    print("%-9s %7s %5s %7s %7s %10.3f %14.4g %12s %12s %8s" % (code, t, r, n, s, float(w), float(ps), sa, sl, other))
    try:
        busy = busy or float(other) > 5.0
    except ValueError:
        pass
    k = (code, int(t))
    best[k] = max(best.get(k, 0.0), float(ps))
print()
print("best of rounds, particle-steps per second:")
for k in sorted(best):
    print("  %-9s threads=%d  %.4g" % (k[0], k[1], best[k]))
def ratio(a, b):
    return "%.2f" % (best[a] / best[b]) if a in best and b in best and best[b] > 0 else "n/a"
print()
print("ratios:")
print("  pendular/YADE, 1 thread : %s   (target >= 10)" % ratio(("pendular", 1), ("yade", 1)))
print("  pendular/YADE, 2 threads: %s" % ratio(("pendular", 2), ("yade", 2)))
print("  pendular 2 threads/1    : %s   (target >= 1.7)" % ratio(("pendular", 2), ("pendular", 1)))
print("  YADE 2 threads/1        : %s" % ratio(("yade", 2), ("yade", 1)))
if ("baseline", 1) in best:
    print("  pendular/baseline, 1 thread : %s" % ratio(("pendular", 1), ("baseline", 1)))
    print("  pendular/baseline, 2 threads: %s" % ratio(("pendular", 2), ("baseline", 2)))
    print("  baseline/YADE, 1 thread     : %s" % ratio(("baseline", 1), ("yade", 1)))
if not have_pendular:
    print("  (pendular not built: ratios unavailable)")
sys.path.insert(0, sys.argv[3])
from round_ratios import print_within_rounds
print_within_rounds(by_round, [
    ("pendular/YADE, 1 thread ", ("pendular", 1, "yade", 1)),
    ("pendular/YADE, 2 threads", ("pendular", 2, "yade", 2)),
    ("pendular 2 threads/1    ", ("pendular", 2, "pendular", 1)),
    ("pendular/baseline, 1 thread ", ("pendular", 1, "baseline", 1)),
    ("baseline/YADE, 1 thread     ", ("baseline", 1, "yade", 1))])
print()
print("others% = CPU used by other processes during a run, in % of one core (should be ~0)")
if busy:
    print("WARNING: other processes used > 5% of a core during some runs: the machine was busy,")
    print("         these numbers are not clean; rerun on an idle machine.")
EOF

[ $failed = 0 ] || exit 4
[ $have_pendular = 1 ] || exit 3
exit 0
