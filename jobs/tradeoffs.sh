#!/bin/bash
# The speed-accuracy study of docs/TRADEOFFS.md: csm run of config/scenes/tradeoffs.yaml (FBS02
# material, 2 x 4 Q8, 100-grain VEs, to 3 %) once as it is ("base") and once per variant, each
# changing one setting with --set, one run at a time, each into OUT_DIR/<variant>/; then
# tools/tradeoffs compares them with the "finest" run (tight hold, smallest step, most grains).
#   usage: jobs/tradeoffs.sh [OUT_DIR]                     (NP ranks, default 2)
#   GRAINS="50 200 400"     grain counts of the grains-N variants; the finest run takes the largest
#   VARIANTS="base finest"  run only these variants (default: all, in the order below)
#   VARIANT_TIMEOUT_S=1800  wall limit of one run; a run cut there is recorded as timed out
#   BASE_SETS="grains.count=400"  overrides of every variant (the base of another series), but
#                           of the keys a variant sets itself
# Resumable: a variant whose folder holds status.txt (csm finished, with success or with a
# stop) is skipped when it was run with the same settings and refused when not; a folder left
# by an interrupted run is moved to OUT_DIR/interrupted/ and the variant is run again. Each
# folder gets variant.txt (its settings) before the run and status.txt (exit status, seconds,
# the 1-minute load average of the machine before and after) after it; csm's stderr is kept in
# stderr.txt.
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/tradeoffs}
scene=$CSM_SCENES/tradeoffs.yaml
grains=${GRAINS:-50 200 400}
base_grains=100  # the scene's grains.count, unless BASE_SETS sets another
for change in ${BASE_SETS:-}; do [ "${change%%=*}" != grains.count ] || base_grains=${change#*=}; done
finest_grains=$(printf '%s\n' "$base_grains" $grains | sort -n | tail -n 1)
require_csm

# The matrix: a name and its --set overrides. The base scene's own value of each knob (the
# FBS02 calibration) is not repeated: gear, hold tolerances 1e-3/1e-2 (loose), trials from the
# last iterate, the contact tangent, full Newton (tangent_every 1), the secant predictor,
# max_increment 2.5e-3 and the 2 x 4 mesh; the variants take the other values. The finest run
# combines the tight hold, the smallest step and the most grains.
names=()
declare -A overrides
variant() {
  names+=("$1")
  overrides[$1]="${*:2}"
}
variant base
for count in $grains; do variant "grains-$count" "grains.count=$count"; done
variant hold-tight dem.stress_tolerance=1e-4 dem.force_tolerance=1e-3
variant hold-looser dem.stress_tolerance=3e-3 dem.force_tolerance=3e-2
variant fire dem.integrator=fire
variant committed-trial dem.trial_start=committed
variant numerical-tangent tangent.kind=numerical
variant modified-newton solver.tangent_every=0
variant axial-predictor solver.predictor=axial
variant step-1e-3 solver.max_increment=1e-3
variant step-5e-3 solver.max_increment=5e-3
variant mesh-4x8 specimen.nx=4 specimen.ny=8 "localisation.element=[0,3]"
variant finest "grains.count=$finest_grains" dem.stress_tolerance=1e-4 dem.force_tolerance=1e-3 \
  solver.max_increment=1e-3

chosen=(${VARIANTS:-${names[*]}})
for name in "${chosen[@]}"; do
  if [ -z "${overrides[$name]+set}" ]; then
    echo "job: unknown variant '$name'; the variants are: ${names[*]}" >&2
    exit 2
  fi
done

# The overrides of a variant, one a line: its own, then those of BASE_SETS on other keys.
changes_of() {
  local change own=" ${overrides[$1]}"
  for change in ${overrides[$1]}; do echo "$change"; done
  for change in ${BASE_SETS:-}; do [[ $own == *" ${change%%=*}="* ]] || echo "$change"; done
}

# What a variant's folder must have been run with: the scene's content, the ranks, the changes.
settings_of() {
  echo "scene=$scene"
  echo "scene_sha1=$(sha1sum "$scene" | cut -d' ' -f1)"
  echo "np=${NP:-2}"
  changes_of "$1" | sed 's/^/set=/'
}

# 0: run it; 1: finished before with these settings, skip it. Refuses other settings.
needs_run() {
  local dir=$1 name=$2
  [ -e "$dir" ] || return 0
  if [ -f "$dir/variant.txt" ] && ! diff -q <(settings_of "$name") "$dir/variant.txt" >/dev/null; then
    echo "job: $dir holds variant '$name' run with other settings (its variant.txt differs" \
         "from the scene and overrides now); move it away to run it again" >&2
    exit 2
  fi
  if [ -f "$dir/status.txt" ]; then
    echo "job: $name already finished ($(head -n 1 "$dir/status.txt")), skipped"
    return 1
  fi
  local aside
  aside=$out/interrupted/$name-$(date +%Y%m%d-%H%M%S)
  mkdir -p "$out/interrupted"
  mv "$dir" "$aside"
  echo "job: $dir held an unfinished run, moved to $aside"
  return 0
}

for name in "${chosen[@]}"; do
  dir=$out/$name
  needs_run "$dir" "$name" || continue
  mkdir -p "$dir"
  settings_of "$name" > "$dir/variant.txt"
  sets=()
  for change in $(changes_of "$name"); do sets+=(--set "$change"); done
  echo "job: $name: csm run ${sets[*]}"
  record_run "$dir" mpi_launch timeout "${VARIANT_TIMEOUT_S:-1800}" "$CSM_BIN" run "$scene" \
    --out "$dir" "${sets[@]}" 2> "$dir/stderr.txt"
  cat "$dir/stderr.txt" >&2
  if [ "$RUN_STATUS" -eq 2 ]; then
    echo "job: csm refused the input of variant '$name' (stderr above): the matrix is wrong" >&2
    exit 2
  fi
done

"$CSM_TOOLS/tradeoffs" "$out" --reference finest
echo "job: table at $out/post/tradeoffs.md, plot at $out/post/pareto.png"
