#!/bin/bash
# A VE that fails after a given load step (CSM_INJECT_VE_FAILURE=KIND:0.0015: every VE fails once
# a step has committed |F22 - 1| > 0.0015; in the smoke scene, whose two elements strain alike,
# that is the step after the reference's first row beyond an axial strain of 0.0015) ends the run
# with exit 1 and the checkpoint of the last committed step, written before the farm stops,
# though checkpoint.every = 0 asks for none; the run's curve is the reference's first rows up to
# that step, and a restart from that checkpoint on another rank count ends with the reference
# curve and fields bit for bit.
# Usage: ve_failure.sh MPIEXEC... -- KIND NP CSM SCENE OUT REFERENCE_RUN   (KIND throw or nan)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
kind=$1 np=$2 csm=$3 scene=$4 out=$5 reference=$6
committed=$(awk -F, 'NR > 1 && $2 > 0.0015 { print $1; exit }' "$reference/curve.csv")
[ -n "$committed" ] || { echo "FAIL: the reference never passes an axial strain of 0.0015" >&2; exit 1; }
checkpoint=$(printf 'checkpoint_%04d.h5' "$committed")
rm -rf "$out"
status=0
"${mpi[@]}" -np "$np" -x "CSM_INJECT_VE_FAILURE=$kind:0.0015" "$csm" run "$scene" --out "$out" \
  --set checkpoint.every=0 > "$out.log" 2>&1 || status=$?
fail() { echo "FAIL: $*" >&2; cat "$out.log" >&2; exit 1; }
[ "$status" -eq 1 ] || fail "the failed run exited with $status, not 1"
grep -q "load step $((committed + 1))" "$out.log" || fail "the error does not name load step $((committed + 1))"
if [ "$kind" = throw ]; then
  grep -q "wrote $out/$checkpoint of the last committed step" "$out.log" ||
    fail "the error does not report the final checkpoint"
fi
[ "$(cd "$out" && echo checkpoint_*.h5)" = "$checkpoint" ] || fail "$checkpoint is not the only checkpoint"
diff <(head -n $((committed + 1)) "$reference/curve.csv" | cut -d, -f1-8,10-) <(cut -d, -f1-8,10- "$out/curve.csv") ||
  fail "the failed run's curve is not the reference's first $committed steps"
"$here/check_checkpoints.py" "$out"
"${mpi[@]}" -np $((np % 3 + 1)) "$csm" run "$scene" --out "$out" --restart "$out/$checkpoint" >> "$out.log" 2>&1 ||
  fail "the restart failed"
"$here/../run/same_curve.sh" "$reference/curve.csv" "$out/curve.csv"
"$here/same_fields.py" "$reference" "$out"
