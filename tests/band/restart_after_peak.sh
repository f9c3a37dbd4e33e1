#!/bin/bash
# Restarts the band run from its first checkpoint after the peak of q (the band has formed by
# then) on NP ranks, in a fresh folder, and asserts the reference curve bit for bit.
# Usage: restart_after_peak.sh MPIEXEC... -- NP CSM SCENE OUT REFERENCE_RUN
set -euo pipefail
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
np=$1 csm=$2 scene=$3 out=$4 reference=$5
checkpoint=$(/usr/bin/python3 - "$reference" <<'PY'
import csv
import glob
import os
import re
import sys

run = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(run, "curve.csv"))))
peak = int(max(rows, key=lambda r: float(r["q"]))["step"])
last = int(rows[-1]["step"])
steps = sorted(int(re.search(r"checkpoint_(\d+)\.h5$", f).group(1))
               for f in glob.glob(os.path.join(run, "checkpoint_*.h5")))
after = [s for s in steps if peak < s < last]
if not after:
    sys.exit(f"no checkpoint after the peak (step {peak}) and before the end (step {last}) "
             f"in {run}: {steps}")
print(os.path.join(run, f"checkpoint_{after[0]:04d}.h5"))
PY
)
echo "restarting from $checkpoint on $np ranks"
"$(dirname "$0")/../run/restarted_run.sh" "${mpi[@]}" -- "$np" "$csm" "$scene" "$out" \
  "$checkpoint" "$reference/curve.csv"
