#!/bin/bash
# Restarts from a checkpoint whose macro section lacks the curve's equilibrium columns (as csm
# wrote them before the acceptance test measured equilibrium) and asserts that it loads with a
# warning, that the restored rows read residual_ratio nan and equilibrium 0, and that the new
# rows are those of the reference run bit for bit.
# Usage: older_checkpoint.sh PYTHON MPIEXEC... -- CSM SCENE OUT CHECKPOINT REFERENCE_CURVE
set -euo pipefail
python=$1
shift
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
csm=$1 scene=$2 out=$3 checkpoint=$4 reference=$5
rm -rf "$out" "$out.h5"
cp "$checkpoint" "$out.h5"
"$python" -c "import h5py, sys
with h5py.File(sys.argv[1], 'r+') as f:
    del f['macro/real/curve_residual_ratio'], f['macro/int/curve_equilibrium']" "$out.h5"
"${mpi[@]}" -np 1 "$csm" run "$scene" --out "$out" --restart "$out.h5" 2> "$out.stderr"
grep -q "warning: the checkpoint's 2 curve rows predate the equilibrium test" "$out.stderr" ||
  { echo "no warning on stderr:" >&2; cat "$out.stderr" >&2; exit 1; }
restored=$(sed -n 2,3p "$out/curve.csv" | cut -d, -f12,13 | tr '\n' ' ')
[ "$restored" = "nan,0 nan,0 " ] || { echo "restored rows: $restored" >&2; exit 1; }
diff <(tail -n +4 "$reference" | cut -d, -f1-8,10-) <(tail -n +4 "$out/curve.csv" | cut -d, -f1-8,10-)
echo "older checkpoint: loaded with a warning, later rows identical"
