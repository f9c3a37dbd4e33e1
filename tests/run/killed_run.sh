#!/bin/bash
# A run killed with SIGKILL mid-way and restarted from its last checkpoint ends with the same
# curve as the uninterrupted run. The kill must hit a live run with a step left: the job exits
# 137 (killed, not finished by itself) and its curve holds fewer rows than the reference's.
# Usage: killed_run.sh MPIEXEC... -- CSM SCENE OUT REFERENCE_CURVE
set -euo pipefail
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
csm=$1 scene=$2 out=$3 reference=$4
rm -rf "$out"
# A session of its own: mpirun gives every rank its own process group, the session holds them all.
setsid "${mpi[@]}" -np 2 "$csm" run "$scene" --out "$out" &
job=$!
# Polled often: steps 3 and 4 of the smoke scene take only ~0.2 s after that checkpoint.
for _ in $(seq 6000); do
  [ -e "$out/checkpoint_0002.h5" ] && break
  sleep 0.01
done
pkill -KILL -s "$job" || true
status=0
wait "$job" 2>/dev/null || status=$?
[ "$status" -eq 137 ] || { echo "the run was not alive at the kill (exit $status)" >&2; exit 1; }
while ps -s "$job" -o stat= | grep -qv '^Z'; do sleep 0.1; done  # every rank is gone
done_rows=$(($(wc -l < "$out/curve.csv") - 1))
all_rows=$(($(wc -l < "$reference") - 1))
[ "$done_rows" -lt "$all_rows" ] ||
  { echo "the kill came after the last step ($done_rows of $all_rows rows)" >&2; exit 1; }
echo "killed after $done_rows of $all_rows steps"
last=$(find "$out" -maxdepth 1 -name 'checkpoint_*.h5' | sort -V | tail -n 1)
[ -n "$last" ] || { echo "no checkpoint was written before the kill" >&2; exit 1; }
[ ! -e "$last.tmp" ] || echo "a half-written $last.tmp was left (expected, it is never read)"
echo "restarting from $last"
"${mpi[@]}" -np 2 "$csm" run "$scene" --out "$out" --restart "$last"
"$(dirname "$0")/same_curve.sh" "$reference" "$out/curve.csv"
