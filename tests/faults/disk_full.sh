#!/bin/bash
# A file-size limit (ulimit -f 100: 100 KiB, a full disk for a 270 kB checkpoint) reached while
# the restarted smoke run writes checkpoint_0004.h5: the run fails (exit 1) with a message naming
# that file and the bytes it needs (rank 0 reserves them before the collective write),
# nothing is published under the final name, checkpoint_0002.h5 is left bit for bit,
# every checkpoint in the folder is intact, and a restart from it without the limit ends with
# the reference curve. Usage: disk_full.sh MPIEXEC... -- NP CSM SCENE OUT REFERENCE_RUN
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
np=$1 csm=$2 scene=$3 out=$4 reference=$5
rm -rf "$out"
mkdir -p "$out"
cp "$reference/checkpoint_0002.h5" "$out/"
fail() { echo "FAIL: $*" >&2; cat "$out.log" >&2; exit 1; }
status=0
# The limit is set inside each rank (mpirun's own shared-memory files would exceed it).
"${mpi[@]}" -np "$np" bash -c 'ulimit -f 100; exec "$0" "$@"' "$csm" run "$scene" --out "$out" \
  --restart "$out/checkpoint_0002.h5" > "$out.log" 2>&1 || status=$?
[ "$status" -eq 1 ] || fail "the run under a 100 KiB file-size limit exited with $status, not 1"
grep -q "cannot reserve the [0-9]* bytes checkpoint $out/checkpoint_0004.h5.tmp needs" "$out.log" ||
  fail "no message naming the checkpoint and the bytes it needs"
cmp "$reference/checkpoint_0002.h5" "$out/checkpoint_0002.h5" || fail "checkpoint_0002.h5 changed"
[ ! -e "$out/checkpoint_0004.h5" ] || fail "a checkpoint_0004.h5 was published"
"$here/check_checkpoints.py" "$out"
"${mpi[@]}" -np "$np" "$csm" run "$scene" --out "$out" --restart "$out/checkpoint_0002.h5" >> "$out.log" 2>&1 ||
  fail "the restart without the limit failed"
"$here/../run/same_curve.sh" "$reference/curve.csv" "$out/curve.csv"
