#!/bin/bash
# Drained biaxial compression (sigma3 held by a servo, F22 shortened by 5e-4 per row to 4 %)
# of single VEs of the FBS02 material: the calibration of the contact law and its spread over
# packing seeds, without the FEM. Each VE is prepared and bonded at the scene's sigma0 and, for
# sigma3 != sigma0, consolidated to sigma3 first (as csm run does). One line per (case, seed,
# sigma3): peak q, strain at the peak, mean q over 3.5-4 %, Z of the packing, and the wall time;
# with two confinements or more, a Mohr-Coulomb fit of the peaks per (case, seed).
#   usage: jobs/ve-calibration.sh [OUT_DIR]
#   CASES    contact overrides, one case per word, keys joined by commas, e.g.
#            CASES="normal_strength=22,shear_strength=22 normal_strength=4,shear_strength=40"
#            (default: fnc = ftc = each of STRENGTHS, default "6 18.85 22")
#   SEEDS    packing seeds (default "1 2 3 4");  SIGMA3_MPA confinements (default "7")
#   VE_SET   extra scene overrides, e.g. VE_SET="--set loading.test=extension"
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/ve-calibration}
require_csm
mkdir -p "$out"
scene="$CSM_SCENES/fbs02-compression.yaml"
python=/usr/bin/python3

if [ -z "${CASES:-}" ]; then
  CASES=""
  for strength in ${STRENGTHS:-6 18.85 22}; do
    CASES+=" normal_strength=$strength,shear_strength=$strength"
  done
fi

# The drained path at sigma3 (Pa) into a file.
write_path() {
  echo "s11,F12,F21,F22" > "$2"
  for i in $(seq 1 80); do
    awk -v i="$i" -v s="$1" 'BEGIN { printf "-%s,0,0,%.6f\n", s, 1 - 5e-4 * i }' >> "$2"
  done
}

# mohr_coulomb NAME SIGMA3:Q...: with two confinements or more, c and phi of the peaks by
# tools/mohr_coulomb into OUT_DIR/NAME-mohr-coulomb, printed; a fit it refuses is reported.
mohr_coulomb() {
  local name=$1 fit="$out/$1-mohr-coulomb"
  shift
  [ $# -ge 2 ] || return 0
  if "$CSM_TOOLS/mohr_coulomb" --points "$@" --out "$fit" > "$fit.log" 2>&1; then
    "$python" -c 'import json, sys; d = json.load(open(sys.argv[1]))
print("Mohr-Coulomb %s: c = %.2f MPa, phi = %.1f deg" % (sys.argv[2], d["c_mpa"], d["phi_deg"]))' \
      "$fit/mohr_coulomb.json" "$name"
  else
    echo "job: no Mohr-Coulomb fit for $name: $(tail -n 1 "$fit.log")" >&2
  fi
}

table="$out/ve-calibration.csv"
echo "case,seed,sigma3_mpa,coordination,peak_q_mpa,peak_strain_pct,late_q_mpa,wall_s" > "$table"
for case in $CASES; do
  case_args=()
  for pair in ${case//,/ }; do case_args+=(--set "contact.$pair"); done
  label=${case//,/_}
  for seed in ${SEEDS:-1 2 3 4}; do
    set_args=("${case_args[@]}" --set "grains.seed=$seed" ${VE_SET:-})
    prepared="$out/${label}_seed${seed}.h5"
    [ -e "$prepared" ] && { echo "job: $prepared exists; choose another OUT_DIR" >&2; exit 2; }
    start=$(date +%s.%N)
    "$CSM_BIN" prepare "$scene" --out "$prepared" "${set_args[@]}" > "$prepared.log"
    prepare_s=$(echo "$(date +%s.%N) - $start" | bc)
    z=$(sed -n 's/.*Z = \([0-9.]*\).*/\1/p' "$prepared.log" | head -n 1)
    peaks=()  # SIGMA3:Q in MPa, for tools/mohr_coulomb
    for mpa in ${SIGMA3_MPA:-7}; do
      run="$out/${label}_seed${seed}_${mpa}MPa"
      require_fresh "$run"
      write_path "${mpa}e6" "$run.path.csv"
      start=$(date +%s.%N)
      # A VE that stops (exit 1: a row without equilibrium) still has its rows; bad input
      # (exit 2) stops the job.
      may_stop "$CSM_BIN" ve "$scene" --path "$run.path.csv" --out "$run" "${set_args[@]}" \
        --set "preparation.cache=$prepared" --set "loading.confining_pressure=${mpa}e6" \
        > "$run.log" || echo "job: $run stopped early (see $run.log); its rows are used" >&2
      wall=$(echo "$(date +%s.%N) - $start + $prepare_s" | bc)
      awk -F, -v c="$label" -v seed="$seed" -v m="$mpa" -v z="$z" -v wall="$wall" '
        NR == 1 { for (k = 1; k <= NF; ++k) col[$k] = k; next }
        { q = ($(col["s11"]) - $(col["s22"])) / 1e6; e = 100 * (1 - $(col["F22"])); n++
          if (n == 1 || q > peak) { peak = q; at = e }
          if (e >= 3.5) { late += q; nl++ } }
        END { printf "%s,%s,%s,%s,%.2f,%.2f,%s,%.1f\n", c, seed, m, z, peak, at,
                     nl ? sprintf("%.2f", late / nl) : "nan", wall }' \
        "$run/ve.csv" >> "$table"
      peaks+=("$mpa:$(tail -n 1 "$table" | cut -d, -f5)")
    done
    mohr_coulomb "${label}_seed${seed}" "${peaks[@]}"
  done
done
column -s, -t "$table"
echo "job: table at $table"
