#!/usr/bin/env bash
# Lists each campaign's runs as done / running / failed / pending.
#   campaign-status.sh 'CAMPAIGN:DIR DIR ...' ...   (Makefile.studies status passes the
#                                                 planned runs of every campaign)
# done: run.h5 exists. failed: run.failed.h5 (the solver stopped on a numerical failure or
# a step limit). running: run.h5.part written to in the last RUNNING_MINUTES minutes
# (default 10). pending: not started, or interrupted (a stale run.h5.part: it is redone).
# Listed: the sample (the first run of every campaign) and each campaign with at least one
# run folder on disk, i.e. one that was started (Make writes a run's folder with its
# scene, before any run); STATUS_ALL=1 lists every campaign's plan, started or not. A
# campaign left out is named in the last line.
set -euo pipefail
minutes=${RUNNING_MINUTES:-10}
all=${STATUS_ALL:-0}
case $all in
  0 | 1) ;;
  *) echo "campaign-status.sh: STATUS_ALL='$all' is refused: allowed: 0 or 1" >&2; exit 2 ;;
esac
hidden=()
for spec in "$@"; do
  campaign=${spec%%:*}
  runs=${spec#*:}
  if [ "$all" = 0 ] && [ "$campaign" != sample ]; then
    started=
    for d in $runs; do if [ -d "$d" ]; then started=1; break; fi; done
    if [ -z "$started" ]; then hidden+=("$campaign"); continue; fi
  fi
  declare -A count=([done]=0 [running]=0 [failed]=0 [pending]=0)
  lines=()
  for d in $runs; do
    note=
    if [ -f "$d/run.h5" ]; then s=done
    elif [ -f "$d/run.h5.part" ] && [ -n "$(find "$d/run.h5.part" -mmin -"$minutes")" ]; then s=running
    elif [ -f "$d/run.failed.h5" ]; then s=failed
    else
      s=pending
      [ -f "$d/run.h5.part" ] && note=" (interrupted: will be redone)"
    fi
    count[$s]=$((count[$s] + 1))
    lines+=("$(printf '  %-8s %s%s' "$s" "$d" "$note")")
  done
  printf '%s: %d done, %d running, %d failed, %d pending\n' "$campaign" "${count[done]}" \
    "${count[running]}" "${count[failed]}" "${count[pending]}"
  [ ${#lines[@]} -eq 0 ] || printf '%s\n' "${lines[@]}"
  unset count
done
if [ ${#hidden[@]} -gt 0 ]; then
  printf '%d campaign%s not shown (no run folder in RUNS): %s; STATUS_ALL=1 lists them\n' \
    ${#hidden[@]} "$([ ${#hidden[@]} -eq 1 ] || echo s)" "${hidden[*]}"
fi
