#!/bin/bash
# A VE that fails at load step 3 (CSM_INJECT_VE_FAILURE=KIND:0.0015: every VE fails once a step
# has committed |F22 - 1| > 0.0015, i.e. after step 2 of the smoke scene) ends the run with exit 1
# and the checkpoint of step 2, written before the farm stops, though checkpoint.every = 0
# asks for none; the run's curve is the reference's first two rows, and a restart from that
# checkpoint on another rank count ends with the reference curve and fields bit for bit.
# Usage: ve_failure.sh MPIEXEC... -- KIND NP CSM SCENE OUT REFERENCE_RUN   (KIND throw or nan)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
kind=$1 np=$2 csm=$3 scene=$4 out=$5 reference=$6
rm -rf "$out"
status=0
"${mpi[@]}" -np "$np" -x "CSM_INJECT_VE_FAILURE=$kind:0.0015" "$csm" run "$scene" --out "$out" \
  --set checkpoint.every=0 > "$out.log" 2>&1 || status=$?
fail() { echo "FAIL: $*" >&2; cat "$out.log" >&2; exit 1; }
[ "$status" -eq 1 ] || fail "the failed run exited with $status, not 1"
grep -q "load step 3" "$out.log" || fail "the error does not name load step 3"
if [ "$kind" = throw ]; then
  grep -q "wrote $out/checkpoint_0002.h5 of the last committed step" "$out.log" ||
    fail "the error does not report the final checkpoint"
fi
[ "$(cd "$out" && echo checkpoint_*.h5)" = checkpoint_0002.h5 ] || fail "checkpoint_0002.h5 is not the only checkpoint"
diff <(head -n 3 "$reference/curve.csv" | cut -d, -f1-8,10-) <(cut -d, -f1-8,10- "$out/curve.csv") ||
  fail "the failed run's curve is not the reference's first two steps"
"$here/check_checkpoints.py" "$out"
"${mpi[@]}" -np $((np % 3 + 1)) "$csm" run "$scene" --out "$out" --restart "$out/checkpoint_0002.h5" >> "$out.log" 2>&1 ||
  fail "the restart failed"
"$here/../run/same_curve.sh" "$reference/curve.csv" "$out/curve.csv"
"$here/same_fields.py" "$reference" "$out"
