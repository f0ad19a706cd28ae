#!/usr/bin/env bash
# Lists each campaign's runs as done / running / failed / pending.
#   campaign-status.sh 'CAMPAIGN:DIR DIR ...' ...   (Makefile.studies status passes the
#                                                 planned runs of every campaign)
# done: run.h5 exists. failed: run.failed.h5 (the solver stopped on a numerical failure or
# a step limit). running: run.h5.part written to in the last RUNNING_MINUTES minutes
# (default 10). pending: not started, or interrupted (a stale run.h5.part: it is redone).
set -euo pipefail
minutes=${RUNNING_MINUTES:-10}
for spec in "$@"; do
  campaign=${spec%%:*}
  runs=${spec#*:}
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
