#!/bin/bash
# Resident memory of a long csm job, rank by rank (issue 37's flat-memory check): runs CMD, reads
# VmRSS from /proc of every csm process the command starts every INTERVAL seconds (default 30)
# into OUT.tsv, then prints per rank the RSS after the warm-up (the first WARMUP_S seconds,
# default 300), at the end, and the growth per hour from a least-squares line over the samples
# after the warm-up (jobs/memory_growth_table.py); with CHECKPOINTS=DIR also the size of every
# checkpoint_*.h5 in DIR. The command's exit status is the job's.
#   usage: jobs/memory-growth.sh OUT.tsv CMD...
#   e.g.   CHECKPOINTS=/tmp/r jobs/memory-growth.sh /tmp/r.rss.tsv jobs/rate-convergence.sh /tmp/r 1e-5
set -euo pipefail
out=${1:?usage: jobs/memory-growth.sh OUT.tsv CMD...}
shift
[ $# -gt 0 ] || { echo "usage: jobs/memory-growth.sh OUT.tsv CMD..." >&2; exit 2; }
interval=${INTERVAL:-30}

# Every process below $1, from the process table's parent ids.
descendants() {
  local children
  children=$(ps -eo pid=,ppid= | awk -v p="$1" '$2 == p { print $1 }')
  for c in $children; do echo "$c"; descendants "$c"; done
}

start=$(date +%s)
"$@" &
job=$!
printf 'seconds\tpid\trss_kib\n' > "$out"
while kill -0 "$job" 2>/dev/null; do
  now=$(( $(date +%s) - start ))
  for pid in $(descendants "$job"); do
    [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = csm ] || continue
    rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2>/dev/null) || continue
    [ -n "$rss" ] && printf '%d\t%d\t%d\n' "$now" "$pid" "$rss" >> "$out"
  done
  sleep "$interval"
done
status=0
wait "$job" || status=$?
/usr/bin/python3 "$(dirname "$0")/memory_growth_table.py" "$out" "${WARMUP_S:-300}" \
  ${CHECKPOINTS:+"$CHECKPOINTS"}
exit "$status"
