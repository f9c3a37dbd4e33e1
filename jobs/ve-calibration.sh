#!/bin/bash
# Drained biaxial compression (sigma3 held by a servo, F22 shortened by 5e-4 per row to 4 %)
# of single VEs of the FBS02 material: the calibration of the bond strength and its spread
# over packing seeds, without the FEM. One line per (strength, seed): peak q, strain at the
# peak, mean q over 3.5-4 %, Z of the packing, and the wall time.
#   usage: jobs/ve-calibration.sh [OUT_DIR]    STRENGTHS="6 18.85 22" SEEDS="1 2 3 4"
#   Extra scene overrides go in VE_SET, e.g. VE_SET="--set loading.test=extension".
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/ve-calibration}
require_csm
mkdir -p "$out"
scene="$CSM_SCENES/fbs02-compression.yaml"
path="$out/drained.csv"
echo "s11,F12,F21,F22" > "$path"
for i in $(seq 1 80); do
  awk -v i="$i" 'BEGIN { printf "-7e6,0,0,%.6f\n", 1 - 5e-4 * i }' >> "$path"
done
table="$out/ve-calibration.csv"
echo "strength,seed,coordination,peak_q_mpa,peak_strain_pct,late_q_mpa,wall_s" > "$table"
for strength in ${STRENGTHS:-6 18.85 22}; do
  for seed in ${SEEDS:-1 2 3 4}; do
    run="$out/s${strength}_seed${seed}"
    require_fresh "$run"
    set_args=(--set "contact.normal_strength=$strength" --set "contact.shear_strength=$strength"
              --set "grains.seed=$seed" ${VE_SET:-})
    start=$(date +%s.%N)
    "$CSM_BIN" prepare "$scene" --out "$run.h5" "${set_args[@]}" > "$run.prepare.log"
    "$CSM_BIN" ve "$scene" --ve "$run.h5" --path "$path" --out "$run" "${set_args[@]}" > "$run.log"
    end=$(date +%s.%N)
    z=$(sed -n 's/.*Z = \([0-9.]*\).*/\1/p' "$run.prepare.log" | head -n 1)
    awk -F, -v s="$strength" -v seed="$seed" -v z="$z" -v wall="$(echo "$end - $start" | bc)" '
      NR == 1 { for (c = 1; c <= NF; ++c) col[$c] = c; next }
      { q = ($(col["s11"]) - $(col["s22"])) / 1e6; e = 100 * (1 - $(col["F22"])); n++
        if (q > peak) { peak = q; at = e }
        if (e >= 3.5) { late += q; nl++ } }
      END { printf "%s,%s,%s,%.2f,%.2f,%.2f,%.1f\n", s, seed, z, peak, at, late / nl, wall }' \
      "$run/ve.csv" >> "$table"
  done
done
column -s, -t "$table"
echo "job: table at $table"
