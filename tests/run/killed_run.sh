#!/bin/bash
# A run killed with SIGKILL mid-way and restarted from its last checkpoint ends with the same
# curve as the uninterrupted run. Usage: killed_run.sh MPIEXEC... -- CSM SCENE OUT REFERENCE_CURVE
set -euo pipefail
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
csm=$1 scene=$2 out=$3 reference=$4
rm -rf "$out"
"${mpi[@]}" -np 2 "$csm" run "$scene" --out "$out" &
pid=$!
for _ in $(seq 600); do
  [ -e "$out/checkpoint_0002.h5" ] && break
  sleep 0.1
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
pkill -9 -f "$csm run $scene --out $out" 2>/dev/null || true
last=$(ls "$out"/checkpoint_*.h5 | sort | tail -n 1)
[ -n "$last" ] || { echo "no checkpoint was written before the kill" >&2; exit 1; }
[ ! -e "$last.tmp" ] || echo "a half-written $last.tmp was left (expected, it is never read)"
echo "restarting from $last"
"${mpi[@]}" -np 2 "$csm" run "$scene" --out "$out" --restart "$last"
"$(dirname "$0")/same_curve.sh" "$reference" "$out/curve.csv"
