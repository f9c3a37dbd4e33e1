#!/bin/bash
# Restarts a run from a checkpoint in a fresh folder and asserts it ends with the reference
# curve. Usage: restarted_run.sh MPIEXEC... -- NP CSM SCENE OUT CHECKPOINT REFERENCE_CURVE [--set ...]
set -euo pipefail
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
np=$1 csm=$2 scene=$3 out=$4 checkpoint=$5 reference=$6
shift 6
rm -rf "$out"
"${mpi[@]}" -np "$np" "$csm" run "$scene" --out "$out" --restart "$checkpoint" "$@"
"$(dirname "$0")/same_curve.sh" "$reference" "$out/curve.csv"
