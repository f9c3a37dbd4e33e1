#!/bin/bash
# The FBS02 compression (sigma3 = 7 MPa, 5 x 10 Q8) with the VE packing of each seed, to the
# peak and the onset of the drop: how much the macro peak, the strain at the peak and the
# modulus depend on the one packing every Gauss point starts from. A run that stops after the
# peak (exit 1, with a checkpoint) still has its peak.
#   usage: jobs/seed-sensitivity.sh [OUT_DIR] [--set key=value ...]   (NP ranks, default 2)
#   SEEDS (default "1 2 3"), FINAL_STRAIN (default 0.03)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/seed-sensitivity}
shift $(( $# > 0 ? 1 : 0 ))
require_csm
mkdir -p "$out"
table="$out/seeds.csv"
echo "seed,peak_q_mpa,peak_strain_pct,secant_modulus_gpa_at_half_peak,last_strain_pct,exit" > "$table"
for seed in ${SEEDS:-1 2 3}; do
  run="$out/seed$seed"
  require_fresh "$run"
  status=0
  may_stop mpi_launch "$CSM_BIN" run "$CSM_SCENES/fbs02-compression.yaml" --out "$run" \
    --set "grains.seed=$seed" --set "loading.final_axial_strain=${FINAL_STRAIN:-0.03}" "$@" ||
    status=1
  /usr/bin/python3 - "$run/curve.csv" "$seed" "$status" >> "$table" <<'PY'
import csv, sys
rows = [(float(r["axial_strain"]), float(r["q"])) for r in csv.DictReader(open(sys.argv[1]))]
if not rows:  # stopped before its first load step converged
    print(f"{sys.argv[2]},nan,nan,nan,0.000,{sys.argv[3]}")
    sys.exit()
strain, q = max(rows, key=lambda r: r[1])
# Secant modulus at the first row past half the peak: the elastic part of the curve.
half = next(r for r in rows if r[1] >= 0.5 * q)
print(f"{sys.argv[2]},{q / 1e6:.2f},{100 * strain:.3f},{half[1] / half[0] / 1e9:.3f},"
      f"{100 * rows[-1][0]:.3f},{sys.argv[3]}")
PY
done
column -s, -t "$table"
echo "job: table at $table"
