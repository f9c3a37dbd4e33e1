#!/bin/bash
# The VE tangents after rupture and sliding, against a forward difference in the loading
# direction: the FBS02 VE (scene packing 0) in drained biaxial compression (s11 = -7 MPa by the
# servo, F22 shortened by 1e-3 per row) to STRAIN, then one more drained row with F22 shortened
# by H only. With d = F(last) - F(last but one) and dP the change of P = J s F^-T over that row,
# it prints |A:d - dP| / |dP| for each tangent kind (condensed, contact, numerical forward with
# perturbation H), A written by `csm ve --tangent` at the row before. P(F) is only
# directionally differentiable where contacts break or slide, so this is a measurement, not a
# test. Every VE run holds tightly (stress tolerance HOLD, force tolerance 10 HOLD), so dP is
# not the hold's noise.
#   usage: jobs/tangent-after-rupture.sh [OUT_DIR]
#   STRAIN (default 0.03), H (default 1e-5), HOLD (default 1e-7)
source "$(dirname "$0")/common.sh"
python=/usr/bin/python3
out=${1:-$CSM_TOP/out/tangent-after-rupture}
require_csm
strain=${STRAIN:-0.03}
h=${H:-1e-5}
hold=${HOLD:-1e-7}
scene="$CSM_SCENES/fbs02-compression.yaml"
if [ -e "$out/path.csv" ]; then
  echo "job: $out already holds a run; choose another folder or move it away" >&2
  exit 2
fi
mkdir -p "$out"

$python - "$strain" "$h" > "$out/path.csv" <<'EOF_PATH'
import sys
strain, h = float(sys.argv[1]), float(sys.argv[2])
rows = round(strain / 1e-3)
print("s11,F12,F21,F22")
for i in range(1, rows + 1):
    print(f"-7e6,0,0,{1 - 1e-3 * i!r}")
print(f"-7e6,0,0,{1 - 1e-3 * rows - h!r}")
EOF_PATH

for kind in condensed contact numerical; do
  "$CSM_BIN" ve "$scene" --path "$out/path.csv" --out "$out/$kind" --tangent \
    --set tangent.kind=$kind --set tangent.scheme=forward --set tangent.perturbation="$h" \
    --set dem.stress_tolerance="$hold" --set dem.force_tolerance="$($python -c "print(10 * $hold)")" \
    --set dem.max_steps=2000000 > "$out/$kind.log"
done

$python - "$out" <<'EOF_REPORT'
import sys
from pathlib import Path
import numpy as np
out = Path(sys.argv[1])

def piola(row):
    F = row[1:5].reshape(2, 2)
    sigma = row[5:9].reshape(2, 2)
    return (np.linalg.det(F) * sigma @ np.linalg.inv(F).T).ravel()

for kind in ("condensed", "contact", "numerical"):
    ve = np.loadtxt(out / kind / "ve.csv", delimiter=",", skiprows=1, ndmin=2)
    A = np.loadtxt(out / kind / "tangent.csv", delimiter=",", skiprows=1, ndmin=2)[-2, 1:]
    d = ve[-1, 1:5] - ve[-2, 1:5]
    dP = piola(ve[-1]) - piola(ve[-2])
    misfit = np.linalg.norm(A.reshape(4, 4) @ d - dP) / np.linalg.norm(dP)
    print(f"{kind}: at axial strain {1 - ve[-2, 4]:.4f}, {int(ve[-2, 12])} broken bonds "
          f"({int(ve[-1, 12] - ve[-2, 12])} more in the probe), |A:d - dP| / |dP| = {misfit:.3g}")
EOF_REPORT
