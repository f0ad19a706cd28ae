#!/usr/bin/env bash
# Wet peer benchmark: throughput of the drained triaxial stage WITH capillary
# bridges, pendular vs YADE 2023.02's Law2_ScGeom_CapillaryPhys_Capillarity, same packing,
# same suction, and the same Young-Laplace data: YADE reads the M(r=...) files that pendular
# writes (pendular-solve bridge --write-yade-tables). Also prints both codes' degree of
# saturation Sr and menisci per particle Km on that packing, at the first step and at the end.
#
# usage: bench/peer/peer_wet.sh WETSTATE.h5 [STEPS]
#
#   WETSTATE.h5  pendular wet restart file (stages [..., "wet", "save_state"]: /state with
#                `meniscus` flags and the attribute `suction`), e.g. /work/paper/wet-state/state.h5
#   STEPS        timed steps per run (default 1000)
#
# Environment:
#   BUILD        pendular build directory (default: build); binary $BUILD/solver/pendular-solve
#   SCENE        pendular scene (default: bench/peer/triaxial-wet-bench.toml)
#   TABLES       folder with YADE's 10 files M(r=1) ... M(r=10); default: written by pendular
#                into a temporary folder (about 10-30 s, not timed). The files are for
#                contact angle 0: the scene's capillary.contact_angle_deg must be 0.
#   THREADS      thread counts to run (default "1"; e.g. "1 2" on an idle machine)
#   REPEATS      rounds (default 1); each (code, threads) keeps its best round
#   NICE         niceness of both codes' runs (default 10: the machine is shared)
#   YADE         yade executable (default: yade)
#   PEER_WARMUP  untimed YADE warm-up steps (default 100)
#   CONFINEMENT, STRAIN_RATE, SKIN: as peer_triaxial.sh (default: the scene's)
#   BASELINE     another pendular build directory, run in each round just before pendular
#                (as peer_triaxial.sh: pendular/baseline and baseline/YADE are added, so that
#                a baseline of known quiet-host ratio carries it over to a busy host)
#
# Suction: the state's `suction` attribute (both codes); surface tension: the scene's
# capillary.surface_tension (default 0.073 N/m). Particle-steps/s = N * steps / wall seconds
# (pendular: the triaxial stage's own timer; YADE: the timed O.run window after warm-up).
# Also printed: YADE's particle-steps per CPU-second of the timed window (less sensitive to
# a busy machine on one thread) and the CPU other processes used meanwhile (others%).
# Exit status: 0 done; 2 usage/input error; 3 pendular not built; 4 a run failed.
set -u -o pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
die() { echo "peer_wet: $*" >&2; exit 2; }

[ $# -ge 1 ] && [ $# -le 2 ] || die "usage: $0 WETSTATE.h5 [STEPS]"
state=$1
steps=${2:-1000}
[ -f "$state" ] || die "no such state file: $state"
case $steps in ''|*[!0-9]*) die "STEPS must be a positive integer, got '$steps'";; esac
[ "$steps" -gt 0 ] || die "STEPS must be > 0"
state=$(cd "$(dirname "$state")" && pwd)/$(basename "$state")

BUILD=${BUILD:-build}
SCENE=${SCENE:-$here/triaxial-wet-bench.toml}
YADE=${YADE:-yade}
REPEATS=${REPEATS:-1}
THREADS=${THREADS:-1}
NICE=${NICE:-10}
solver=$BUILD/solver/pendular-solve
[ -x "$solver" ] || { echo "peer_wet: pendular is not built: no executable $solver (set BUILD=<dir>)" >&2; exit 3; }
baseline=
if [ -n "${BASELINE:-}" ]; then
    baseline=$BASELINE/solver/pendular-solve
    [ -x "$baseline" ] || die "BASELINE=$BASELINE has no executable solver/pendular-solve"
fi
command -v "$YADE" >/dev/null 2>&1 || die "YADE not found ('$YADE'); apt-get install -y yade"

PY=
for c in /usr/bin/python3 python3; do
    if command -v "$c" >/dev/null 2>&1 && "$c" -c 'import h5py' 2>/dev/null; then PY=$c; break; fi
done
[ -n "$PY" ] || die "need a python3 with h5py (apt-get install python3-h5py)"

read -r scene_conf scene_rate scene_skin scene_gamma scene_theta < <("$PY" - "$SCENE" <<'PYEOF'
import sys
try:
    import tomllib
    with open(sys.argv[1], "rb") as f:
        d = tomllib.load(f)
    lo, en, ca = d.get("loading", {}), d.get("engine", {}), d.get("capillary", {})
    print(lo.get("confinement", "-"), lo.get("strain_rate", "-"), en.get("skin_ratio", "-"),
          ca.get("surface_tension", "-"), ca.get("contact_angle_deg", "-"))
except Exception:
    print("- - - - -")
PYEOF
)
[ "${scene_conf:--}" = - ] && scene_conf=10000
[ "${scene_rate:--}" = - ] && scene_rate=1.0
[ "${scene_skin:--}" = - ] && scene_skin=0.3
[ "${scene_gamma:--}" = - ] && scene_gamma=0.073
[ "${scene_theta:--}" = - ] && scene_theta=0
CONFINEMENT=${CONFINEMENT:-$scene_conf}
STRAIN_RATE=${STRAIN_RATE:-$scene_rate}
SKIN=${SKIN:--$scene_skin}
awk -v t="$scene_theta" 'BEGIN{exit !(t == 0)}' || die "scene contact angle is $scene_theta deg; YADE's files are written for 0"

read -r N step0 state_dt suction < <("$PY" -c '
import h5py, sys
g = h5py.File(sys.argv[1], "r")["state"]
if "meniscus" not in g or "suction" not in g.attrs:
    sys.exit("not a wet state: no /state/meniscus or no suction attribute")
print(g["radius"].shape[0], int(g.attrs["step"]), repr(float(g.attrs["timestep"])), repr(float(g.attrs["suction"])))' "$state") \
    || die "cannot read a wet /state (radius, step, timestep, suction, meniscus) from $state"
[ -n "${N:-}" ] || die "cannot read /state from $state"
# engine.max_steps counts the run's own steps. A BASELINE build from before that (its
# max_steps was the absolute step number, which a restart carries over) needs the state's
# step added: BASELINE_MAX_STEPS, by default state step + steps; set it to the plain
# step count for a newer baseline.
BASELINE_MAX_STEPS=${BASELINE_MAX_STEPS:-$((step0 + steps))}
[[ "$BASELINE_MAX_STEPS" =~ ^[0-9]+$ ]] || die "BASELINE_MAX_STEPS='$BASELINE_MAX_STEPS': allowed: a whole number of steps"
export PEER_DT=${PEER_DT:-$state_dt}

work=$(mktemp -d "${TMPDIR:-/tmp}/peer_wet.XXXXXX") || die "mktemp failed"
trap 'rm -rf "$work"' EXIT
results=$work/results.tsv
: >"$results"
failed=0

echo "peer_wet: $(date -u +%FT%TZ) host=$(hostname) cores=$(nproc) load=$(cut -d' ' -f1-3 /proc/loadavg)"
echo "peer_wet: state=$state N=$N state_step=$step0 dt=$state_dt suction=$suction Pa gamma=$scene_gamma N/m steps=$steps"
echo "peer_wet: confinement=$CONFINEMENT Pa strain_rate=$STRAIN_RATE 1/s skin=$SKIN threads=[$THREADS] repeats=$REPEATS nice=$NICE"

if [ -z "${TABLES:-}" ]; then
    TABLES=$work/tables
    echo "peer_wet: writing YADE capillary files with pendular ($solver bridge --write-yade-tables $TABLES) ..." >&2
    nice -n "$NICE" "$solver" bridge --write-yade-tables "$TABLES" >"$work/tables.log" 2>&1 \
        || { tail -n 20 "$work/tables.log" >&2; die "pendular could not write the YADE files"; }
fi
for f in 'M(r=1)' 'M(r=1.1)' 'M(r=1.25)' 'M(r=1.5)' 'M(r=1.75)' 'M(r=2)' 'M(r=3)' 'M(r=4)' 'M(r=5)' 'M(r=10)'; do
    [ -f "$TABLES/$f" ] || die "no capillary file '$f' in $TABLES"
done
echo "peer_wet: tables=$TABLES"

# measured LOGFILE CMD...: as peer_triaxial.sh (LOGFILE.other: CPU of the rest of the machine, wall)
measured() {
    local log=$1; shift
    "$PY" - "$log" "$@" <<'PYEOF'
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
    f.write("%.3f %.3f %.3f\n" % (busy() - b0 - (r.ru_utime + r.ru_stime), wall, r.ru_utime + r.ru_stime))
sys.exit(rc)
PYEOF
}
other_pct() { awk '{ if ($2 > 0) printf "%.1f", 100 * $1 / $2; else print "nan" }' "$1.other" 2>/dev/null || echo nan; }

run_pendular() { # threads round [executable label]
    local t=$1 r=$2 bin=${3:-$solver} label=${4:-pendular}
    local out=$work/${label}_t$1_r$2
    mkdir -p "$out"
    if ! measured "$out.log" nice -n "$NICE" "$bin" run "$SCENE" --from "$state" --out "$out" --threads "$t" --quiet \
            --set engine.max_steps="$([ "$bin" = "$solver" ] && echo "$steps" || echo "$BASELINE_MAX_STEPS")" --set capillary.suction="$suction" \
            --set capillary.surface_tension="$scene_gamma"; then
        echo "peer_wet: $label failed (threads=$t round=$r); log:" >&2
        tail -n 20 "$out.log" >&2
        failed=1; return
    fi
    "$PY" - "$out/run.h5" "$N" "$t" "$r" "$(other_pct "$out.log")" "$out.log.other" "$label" >>"$results" <<'PYEOF' || { echo "peer_wet: cannot read $out/run.h5" >&2; failed=1; }
import sys, h5py
path, n, t, r, other, oth = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5], sys.argv[6]
label = sys.argv[7]
with h5py.File(path, "r") as f:
    names = [k for k in f["stages"].keys() if k.endswith("_triaxial")]
    if not names:
        sys.exit("no /stages/<k>_triaxial group in " + path)
    order = lambda k: (int(k.split("_", 1)[0]) if k.split("_", 1)[0].isdigit() else -1, k)
    g = f["stages"][max(names, key=order)]
    steps, wall = int(g.attrs["steps"]), float(g.attrs["wall_seconds"])
    thr = int(g.attrs["threads"]) if "threads" in g.attrs else t
    dt = float(f.attrs["timestep"]) if "timestep" in f.attrs else float("nan")
    s = f["series"]
    sr, km, fm = s["saturation"][...], s["menisci_per_particle"][...], s["mean_capillary_force"][...]
    i0 = next((i for i in range(len(sr)) if sr[i] > 0), 0)   # first row with the menisci evaluated
with open(path + ".dt", "w") as fdt:
    fdt.write(repr(dt) + "\n")
cpu = float(open(oth).read().split()[2])   # whole process (start-up, table build, output included)
print("%s\t%d\t%d\t%d\t%d\t%.6f\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%s"
      % (label, thr, r, n, steps, wall, n * steps / wall, n * steps / cpu, sr[i0], km[i0], sr[-1], km[-1], fm[-1], other))
PYEOF
    local dt
    dt=$(cat "$out/run.h5.dt" 2>/dev/null || echo nan)
    if [ "$dt" != nan ] && [ "$dt" != "$PEER_DT" ]; then
        echo "peer_wet: pendular ran with dt=$dt s (state: $state_dt s); YADE uses the same" >&2
        PEER_DT=$dt
    fi
}

run_yade() { # threads round
    local t=$1 r=$2 log=$work/yade_t$1_r$2.log line
    if ! PEER_WARMUP=${PEER_WARMUP:-100} measured "$log" nice -n "$NICE" "$YADE" -n -j "$t" -x "$here/yade_wet_steprate.py" \
            "$state" "$steps" "$STRAIN_RATE" "$CONFINEMENT" "$SKIN" "$TABLES" "$suction" "$scene_gamma"; then
        echo "peer_wet: YADE failed (threads=$t round=$r); log:" >&2
        tail -n 20 "$log" >&2
        failed=1; return
    fi
    line=$(grep -m1 '^{"code": "yade"' "$log") || { echo "peer_wet: no JSON line in YADE output ($log)" >&2; tail -n 20 "$log" >&2; failed=1; return; }
    grep '^\[yade-wet-peer\]' "$log" | sed 's/^/peer_wet:   /' >&2
    "$PY" - "$line" "$r" "$(other_pct "$log")" >>"$results" <<'PYEOF'
import sys, json
d, r, other = json.loads(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
print("yade\t%d\t%d\t%d\t%d\t%.6f\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%s"
      % (d["threads"], r, d["particles"], d["steps"], d["wall_seconds"], d["particle_steps_per_second"],
         d["particles"] * d["steps"] / d["cpu_seconds"] if d["cpu_seconds"] > 0 else float("nan"),
         d["sr_step1"], d["km_step1"], d["sr_end"], d["km_end"], d["mean_fcap_end"], other))
PYEOF
}

for r in $(seq 1 "$REPEATS"); do
    for t in $THREADS; do
        if [ -n "$baseline" ]; then
            echo "peer_wet: round $r/$REPEATS threads=$t: baseline ..." >&2
            run_pendular "$t" "$r" "$baseline" baseline
        fi
        echo "peer_wet: round $r/$REPEATS threads=$t: pendular ..." >&2
        run_pendular "$t" "$r"
        echo "peer_wet: round $r/$REPEATS threads=$t: yade ..." >&2
        run_yade "$t" "$r"
    done
done

"$PY" - "$results" "$here" <<'PYEOF'
import sys
sys.path.insert(0, sys.argv[2])
from round_ratios import print_within_rounds
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
print()
print("%-9s %3s %3s %6s %6s %8s %11s %11s %8s %6s %8s %6s %10s %7s" % ("code", "thr", "rnd", "N", "steps", "wall_s",
      "psteps/s", "psteps/cpu-s", "Sr0_%", "Km0", "Sr_end_%", "Km_end", "<Fcap>_N", "others%"))
best, wet, by_round = {}, {}, {}
busy = False
for code, t, r, n, s, w, ps, pc, sr0, km0, sr1, km1, fm, other in rows:
    by_round[(code, int(t), int(r))] = float(ps)
    print("%-9s %3s %3s %6s %6s %8.2f %11.4g %11.4g %8.5g %6.4g %8.5g %6.4g %10.5g %7s"
          % (code, t, r, n, s, float(w), float(ps), float(pc), float(sr0), float(km0), float(sr1), float(km1), float(fm), other))
    try:
        busy = busy or float(other) > 5.0
    except ValueError:
        pass
    k = (code, int(t))
    best[k] = max(best.get(k, 0.0), float(ps))
    wet[code] = (float(sr0), float(km0), float(sr1), float(km1), float(fm))
print()
print("best of rounds, particle-steps per second (wall):")
for k in sorted(best):
    print("  %-9s threads=%d  %.4g" % (k[0], k[1], best[k]))
print("ratios pendular/YADE (wall):")
for t in sorted({k[1] for k in best}):
    a, b = best.get(("pendular", t)), best.get(("yade", t))
    print("  threads=%d: %s" % (t, "%.2f" % (a / b) if a and b else "n/a"))
    c = best.get(("baseline", t))
    if c:
        print("  threads=%d: pendular/baseline %.2f, baseline/YADE %s" % (t, a / c if a else float("nan"),
              "%.2f" % (c / b) if b else "n/a"))
names = {"pendular": "pendular", "baseline": "baseline", "yade": "YADE"}
print_within_rounds(by_round, [("%s/%s, %d thread%s" % (names[a], names[b], t, "s" if t > 1 else ""), (a, t, b, t))
                               for a, b in (("pendular", "yade"), ("pendular", "baseline"), ("baseline", "yade"))
                               for t in sorted({k[1] for k in best})])
if "pendular" in wet and "yade" in wet:
    p, y = wet["pendular"], wet["yade"]
    print("same packing and suction (first evaluated step / end of the run):")
    print("  Sr  pendular %.5g / %.5g %%   YADE %.5g / %.5g %%   YADE/pendular %.4f / %.4f" % (p[0], p[2], y[0], y[2], y[0] / p[0], y[2] / p[2]))
    print("  Km  pendular %.5g / %.5g     YADE %.5g / %.5g" % (p[1], p[3], y[1], y[3]))
    print("  mean capillary force at the end: pendular %.5g N, YADE %.5g N" % (p[4], y[4]))
print()
print("psteps/cpu-s: YADE = timed window's own CPU; pendular = whole process CPU (start-up, table, output included)")
print("others% = CPU used by other processes during a run, in % of one core (should be ~0)")
if busy:
    print("WARNING: other processes used > 5% of a core during some runs: the machine was busy,")
    print("         these numbers are not clean; rerun on an idle machine.")
PYEOF

[ $failed = 0 ] || exit 4
exit 0
