#!/usr/bin/env bash
# Mutation check: does the test suite notice wrong physics?
#
#   scripts/mutate.sh [-R REGEX] [-E REGEX] [-m NAME[,NAME...]] [-o REPORT.md] [--list]
#
# Plants one error at a time (a table below: file, an exact piece of its text, the text that
# replaces it, and the value tests expected to notice) in a scratch copy of the source tree,
# rebuilds it (ccache: only what the error touches compiles), runs the test suite there,
# records which tests failed, and puts the file back. The worktree itself is never edited.
#
#   -R REGEX   ctest -R: the tests to run (default: all)
#   -E REGEX   ctest -E: tests left out (default '^studies\.': the campaign layer, no
#              physics, and the Slurm test starts daemons)
#   -m NAMES   only these mutations (comma-separated names, see --list)
#   -o FILE    also write the result table (Markdown) to FILE, a row as each mutation ends
#   --list     print the mutations (and how often each text occurs in the source) and exit
#
# Environment: MUTATE_SCRATCH (default build-mutate/ in the source tree: ignored by git, and
# under the same CCACHE_BASEDIR as the normal build, so the first build mostly hits the
# cache), JOBS (default 2: build and ctest parallelism), CCACHE_DIR / CCACHE_BASEDIR as for
# any build. The scratch copy is the source tree as it is on disk (tracked and untracked,
# not ignored, files), re-synchronised at every start; its build folder is kept between
# starts.
#
# A mutation counts as caught when at least one of its value tests fails: a test that
# compares with an independent value (closed form, exact solver, recomputation), not one
# that only checks consistency between two parts of the code. The table lists every test
# that failed, value test or not. Exit status 0 when every mutation was planted, built and
# caught; 1 otherwise (the table says which and why); 2 for bad usage. Each test may take
# 300 s at most (ctest --timeout, unless the test sets its own): an error that makes runs
# unstable lets them crawl to that limit. Not run by CI: a pass over the whole list takes
# about an hour on two cores; the last result is in docs/testing.md ("Mutation check").
set -euo pipefail

SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
SCRATCH=${MUTATE_SCRATCH:-$SRC/build-mutate}
TREE=$SCRATCH/tree
BUILD=$TREE/build
JOBS=${JOBS:-2}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$SRC}
select_tests="" exclude_tests='^studies\.' only="" report="" list=0

usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; }
while [[ $# -gt 0 ]]; do
  case $1 in
    -R) select_tests=${2?}; shift 2 ;;
    -E) exclude_tests=${2?}; shift 2 ;;
    -m) only=${2?}; shift 2 ;;
    -o) report=${2?}; shift 2 ;;
    --list) list=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "mutate.sh: unknown option '$1' (allowed: -R, -E, -m, -o, --list, --help)" >&2; exit 2 ;;
  esac
done

# --- The planted errors ---------------------------------------------------------------------
# name | file | exact text (every occurrence is replaced) | replacement | value tests (ERE
# over ctest names). The texts are whole statements of the physics code, so that edits
# elsewhere in a file do not move them; a text that is no longer found is reported, never
# skipped silently.
MUTATIONS=()
mutation() { MUTATIONS+=("$1"$'\t'"$2"$'\t'"$3"$'\t'"$4"$'\t'"$5"); }

mutation friction_engine solver/engine/simulation.cpp \
  'const double mu = contact_law.friction_coefficient();' \
  'const double mu = 1.05 * contact_law.friction_coefficient();' \
  '^EngineValues\.SlidingSphereOnSphereReachesCoulombLimit$'
mutation friction_law solver/physics/elastic_coulomb.hpp \
  'return std::tan(friction_deg * std::numbers::pi / 180.0);' \
  'return 1.05 * std::tan(friction_deg * std::numbers::pi / 180.0);' \
  '^EngineValues\.SlidingSphereOnSphereReachesCoulombLimit$'
mutation local_damping solver/engine/simulation.cpp \
  'const LocalDamping damp(lambda);' \
  'const LocalDamping damp(0.9 * lambda);' \
  '^EngineValues\.LocalDamping'
mutation colour_bar_swapped render/network_scene.cpp \
  'force_lookup_table(lo * 1e6, hi * 1e6)' \
  'force_lookup_table(hi * 1e6, lo * 1e6)' \
  '^ColourBar\.'
# Kn and Kt in the step and in the energy bookkeeping at once (one function, one constant).
mutation normal_stiffness solver/physics/elastic_coulomb.hpp \
  'return 2.0 * young * r1 * r2 / (r1 + r2);' \
  'return 1.05 * 2.0 * young * r1 * r2 / (r1 + r2);' \
  '^EngineValues\.NormalForceIsKnTimesOverlap$'
mutation stiffness_ratio solver/engine/simulation.cpp \
  'contact_law.stiffness_ratio;' \
  '0.9 * contact_law.stiffness_ratio;' \
  '^EngineValues\.ShearForceIsKtTimesTangentialDisplacement$'
mutation timestep solver/engine/simulation.cpp \
  'timestep = engine.timestep_safety * critical_timestep(' \
  'timestep = 1.1 * engine.timestep_safety * critical_timestep(' \
  '^EngineValues\.TimestepFromSceneValues$'
mutation wall_stiffness solver/physics/elastic_coulomb.hpp \
  'return 2.0 * young * r;' \
  'return 1.05 * 2.0 * young * r;' \
  '^(EngineValues\.(SphereSlidingOnWall|LocalDampingUnderWallForce)|WallLimit\.WallForceOnSphereEqualsHugeSphereForce)'
mutation meniscus_force solver/bridge/capillary_table.cpp \
  '2.0 * pi * cond_.surface_tension * R2' \
  '1.05 * 2.0 * pi * cond_.surface_tension * R2' \
  '^MeniscusLifeCycle\.ForceFollowsYoungLaplaceAndBreaksAtRupture$'
mutation rupture_distance solver/bridge/capillary_table.cpp \
  'table_.rupture_separation(' \
  '1.05 * table_.rupture_separation(' \
  '^MeniscusLifeCycle\.ForceFollowsYoungLaplaceAndBreaksAtRupture$'
mutation gorge_force solver/bridge/young_laplace.cpp \
  'b.force = b.neck_radius + 0.5 * c.suction_star * b.neck_radius * b.neck_radius;' \
  'b.force = b.neck_radius + 0.55 * c.suction_star * b.neck_radius * b.neck_radius;' \
  '^(YoungLaplace\.(FirstIntegral|NeckRadius)|Rabinovich\.VanishingBridgeAtContactIsDerjaguin|Willett\.AnalyticFormAtContactIsDerjaguin)'
mutation saturation solver/engine/capillary_state.cpp \
  '100.0 * s.volume / pores' \
  '105.0 * s.volume / pores' \
  '^WetPacking\.DryingHoldsMoreMenisciAndBookkeepingMatchesSnapshot$'
mutation menisci_per_particle solver/engine/capillary_state.cpp \
  '2.0 * double(s.menisci) / double(P.size())' \
  '2.1 * double(s.menisci) / double(P.size())' \
  '^WetPacking\.DryingHoldsMoreMenisciAndBookkeepingMatchesSnapshot$'
mutation mohr_coulomb_angle postproc/mohr_coulomb.cpp \
  'f.phi_deg = std::asin(a) * rad_to_deg;' \
  'f.phi_deg = 1.05 * std::asin(a) * rad_to_deg;' \
  '^postproc\..*MohrCoulombFit\.(HandWorkedThreePoints|ExactRecoveryFromNoiseFreeStates)'
# Beyond the twelve: errors of the same kind elsewhere in the step.
mutation rotational_inertia solver/engine/particles.cpp \
  'inertia.push_back(0.4 * m * r * r);' \
  'inertia.push_back(0.5 * m * r * r);' \
  '^EngineValues\.ShearForceIsKtTimesTangentialDisplacement$'
mutation sphere_mass solver/engine/particles.cpp \
  'const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;' \
  'const double m = 1.05 * density * 4.0 / 3.0 * std::numbers::pi * r * r * r;' \
  '^EngineValues\.(LocalDampingUnderWallForce|TimestepFromSceneValues)$'
mutation contact_arm solver/engine/pair_lanes.hpp \
  'const double ai = radius_i[q] + 0.5 * un, aj = radius_j[q] + 0.5 * un;' \
  'const double ai = radius_i[q], aj = radius_j[q];' \
  '^EngineValues\.ShearForceIsKtTimesTangentialDisplacement$'
mutation shear_increment_sign solver/physics/elastic_coulomb.hpp \
  'const double ktdt = kt * dt;' \
  'const double ktdt = -kt * dt;' \
  '^EngineValues\.ShearForceIsKtTimesTangentialDisplacement$'
mutation gravity solver/engine/simulation.cpp \
  'lanes::store_row(force[p].data(), mass[p] * gravity_row);' \
  'lanes::store_row(force[p].data(), 0.95 * mass[p] * gravity_row);' \
  '^EngineValues\.LocalDampingUnderGravity$'
mutation position_update solver/engine/simulation.cpp \
  'const lanes::Row x_new = load_row(position[p].data()) + dt * v_new;' \
  'const lanes::Row x_new = load_row(position[p].data()) + dt * v;' \
  '^EngineValues\.LocalDampingUnderGravity$'
mutation suction_scale solver/bridge/capillary_table.cpp \
  'const double r = R2 / R1, u = cond_.suction * R2 / cond_.surface_tension;' \
  'const double r = R2 / R1, u = cond_.suction * R1 / cond_.surface_tension;' \
  '^MeniscusLifeCycle\.ForceFollowsYoungLaplaceAndBreaksAtRupture$'

field() { cut -f"$2" <<<"$1"; }
if ((list)); then
  for m in "${MUTATIONS[@]}"; do
    printf '%s\n  %s (text found %s times)\n  - %s\n  + %s\n  value tests: %s\n' \
      "$(field "$m" 1)" "$(field "$m" 2)" "$(grep -cF -- "$(field "$m" 3)" "$SRC/$(field "$m" 2)")" \
      "$(field "$m" 3)" "$(field "$m" 4)" "$(field "$m" 5)"
  done
  exit 0
fi
if [[ -n $only ]]; then
  for name in ${only//,/ }; do
    printf '%s\n' "${MUTATIONS[@]}" | cut -f1 | grep -qx -- "$name" ||
      { echo "mutate.sh: option -m: no mutation named '$name' (see --list)" >&2; exit 2; }
  done
fi

# --- The scratch copy -----------------------------------------------------------------------
log() { printf '[%s] %s\n' "$(date -u +%H:%M:%S)" "$*" >&2; }
mkdir -p "$TREE"
# Changed files only, by content, so that the kept build recompiles nothing else; copied with
# a new time stamp (an older one than the objects of a planted error would leave them).
log "synchronising $TREE with $SRC"
(cd "$SRC" && git ls-files -z --cached --others --exclude-standard) |
  while IFS= read -r -d '' f; do
    [[ -f $SRC/$f ]] || continue
    if ! cmp -s "$SRC/$f" "$TREE/$f"; then
      mkdir -p "$(dirname "$TREE/$f")"
      cp "$SRC/$f" "$TREE/$f"
    fi
  done

build() { cmake --build "$BUILD" -j "$JOBS" >"$SCRATCH/build.log" 2>&1; }
# Runs the selection; prints the names of the tests that failed, one a line.
run_suite() {
  local args=(-j "$JOBS" --timeout 300)
  [[ -n $select_tests ]] && args+=(-R "$select_tests")
  [[ -n $exclude_tests ]] && args+=(-E "$exclude_tests")
  rm -f "$BUILD/Testing/Temporary/LastTestsFailed.log"
  (cd "$BUILD" && ctest "${args[@]}" >"$SCRATCH/ctest.log" 2>&1) || true
  if [[ -f $BUILD/Testing/Temporary/LastTestsFailed.log ]]; then
    cut -d: -f2- "$BUILD/Testing/Temporary/LastTestsFailed.log"
  fi
}

log "configuring and building the unmodified copy"
# Benchmarks are not tests: not built.
cmake -S "$TREE" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DPENDULAR_BUILD_BENCH=OFF >"$SCRATCH/configure.log" 2>&1 ||
  { echo "mutate.sh: configure failed, see $SCRATCH/configure.log" >&2; exit 1; }
build || { echo "mutate.sh: the unmodified tree does not build, see $SCRATCH/build.log" >&2; exit 1; }
selected_args=()
[[ -n $select_tests ]] && selected_args+=(-R "$select_tests")
[[ -n $exclude_tests ]] && selected_args+=(-E "$exclude_tests")
selected=$(cd "$BUILD" && ctest -N "${selected_args[@]}" | sed -n 's/^ *Test *#[0-9]*: //p')
log "running the $(wc -l <<<"$selected") selected tests on the unmodified copy"
t0=$(date +%s)
baseline=$(run_suite)
log "baseline: $(($(date +%s) - t0)) s, $(grep -c . <<<"$baseline" || true) failed"
[[ -n $baseline ]] && log "failing before any mutation (left out of the attribution): $(tr '\n' ' ' <<<"$baseline")"

# --- One mutation at a time -----------------------------------------------------------------
planted=""
restore() { [[ -n $planted ]] && cp "$SCRATCH/original" "$TREE/$planted"; planted=""; }
trap restore EXIT
sed_text() { printf '%s' "$1" | sed -e 's/[]\/$*.^[]/\\&/g'; }
sed_replacement() { printf '%s' "$1" | sed -e 's/[\/&]/\\&/g'; }

rows=() missed=0
header="| mutation | file | planted | verdict | value tests that failed | other tests that failed |"
# Rows are written as they come (a long pass can be stopped and still leave its table).
[[ -n $report ]] && printf '%s\n|---|---|---|---|---|---|\n' "$header" >"$report"
for m in "${MUTATIONS[@]}"; do
  name=$(field "$m" 1) file=$(field "$m" 2) text=$(field "$m" 3) repl=$(field "$m" 4)
  value=$(field "$m" 5)
  if [[ -n $only ]] && ! grep -qx -- "$name" <<<"${only//,/$'\n'}"; then continue; fi
  verdict="" failed="" caught=""
  if ! grep -qF -- "$text" "$TREE/$file"; then
    verdict="NOT PLANTED: text not found in $file"
  else
    cp "$TREE/$file" "$SCRATCH/original"
    planted=$file
    sed -i "s/$(sed_text "$text")/$(sed_replacement "$repl")/g" "$TREE/$file"
    if cmp -s "$SCRATCH/original" "$TREE/$file"; then
      verdict="NOT PLANTED: replacement left $file unchanged"
    else
      log "$name: building"
      t0=$(date +%s)
      if ! build; then
        verdict="NOT BUILT (see the build log of a single run: -m $name)"
      else
        t1=$(date +%s)
        log "$name: built in $((t1 - t0)) s, testing"
        failed=$(run_suite | grep -vxF -f <(printf '%s\n' "$baseline" | grep .) || true)
        log "$name: tests $(($(date +%s) - t1)) s, $(grep -c . <<<"$failed" || true) failed"
        caught=$(grep -E -- "$value" <<<"$failed" || true)
        if [[ -n $caught ]]; then verdict="caught"
        elif ! grep -qE -- "$value" <<<"$selected"; then verdict="NOT CHECKED: no value test selected"
        else verdict="MISSED"; fi
      fi
    fi
    restore
  fi
  [[ $verdict == caught ]] || missed=$((missed + 1))
  others=$(grep -vxF -f <(printf '%s\n' "$caught" | grep .) <<<"$failed" | grep . || true)
  # every test that failed, by name, and ctest's output
  printf '%s\n' "$failed" >"$SCRATCH/failed-$name.txt"
  [[ -f $SCRATCH/ctest.log ]] && mv "$SCRATCH/ctest.log" "$SCRATCH/ctest-$name.log"
  row="| \`$name\` | \`$file\` | \`$text\` → \`$repl\` | $verdict | $(
    [[ -n $caught ]] && tr '\n' ' ' <<<"$caught" | sed 's/ $//; s/ /, /g') | $(
    grep -c . <<<"$others" || true) |"
  rows+=("$row")
  [[ -n $report ]] && printf '%s\n' "$row" >>"$report"
  log "$name: $verdict"
done
log "rebuilding the unmodified copy"
build || true

printf '%s\n|---|---|---|---|---|---|\n' "$header"
printf '%s\n' "${rows[@]}"
log "every test that failed, per mutation: $SCRATCH/failed-NAME.txt (ctest's output: ctest-NAME.log)"
exit $((missed > 0))
