#!/bin/bash
# Interleaved timing of csm builds, one program at a time, so that every build meets the same
# spells of a shared machine's speed (docs/PERFORMANCE.md compares stages this way):
#   kernel  each build's bench/peers/csm_peer_dem --steps STEPS --repeats REPS in turn, ROUNDS
#           rounds; prints the fastest CPU ns per particle-step of each build and variant;
#   scene   each build's `mpirun -np 2 csm run config/scenes/yade-biaxial.yaml` (3 load steps)
#           in turn, ROUNDS rounds; prints the least CPU (user + sys of the process tree) and
#           the least wall time of each build.
#
# Usage: bench/compare_builds.sh kernel|scene ROUNDS BUILD_DIR...
# Environment: STEPS (default 10000) and REPS (default 10) of the kernel runs; VE, a prepared
#   yade-biaxial VE for the scene runs (default: prepared once with the first build, with the
#   tight equilibrium tests of bench/peers/run_peers.sh).
set -euo pipefail

fail() { echo "compare_builds.sh: $*" >&2; exit 2; }

[ $# -ge 3 ] || fail "usage: compare_builds.sh kernel|scene ROUNDS BUILD_DIR..."
mode=$1
rounds=$2
shift 2
[[ "$mode" == kernel || "$mode" == scene ]] || fail "the mode must be kernel or scene, got '$mode'"
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || fail "ROUNDS must be a positive integer, got '$rounds'"
steps=${STEPS:-10000}
reps=${REPS:-10}
repo=$(realpath "$(dirname "$(realpath "$0")")/..")
builds=()
for b in "$@"; do
  exe=$b/bench/peers/csm_peer_dem
  [ "$mode" == scene ] && exe=$b/comm/app/csm
  [ -x "$exe" ] || fail "$exe not found"
  builds+=("$(realpath "$b")")
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

kernel_round() {  # kernel_round BUILD: "BUILD VARIANT CPU_NS" lines of one run
  "$1/bench/peers/csm_peer_dem" --out "$work/k.$RANDOM$RANDOM" --steps "$steps" --repeats "$reps" |
    sed -nE "s|^csm ([a-z+]+):.*\(wall\), ([0-9.]+) \(CPU\).*|$1 \1 \2|p"
}

scene_round() {  # scene_round BUILD: "BUILD CPU_S WALL_S" of one run
  local out=$work/s.$RANDOM$RANDOM
  /usr/bin/time -f "%U %S %e" -o "$work/time" mpirun --allow-run-as-root --oversubscribe -np 2 \
    "$1/comm/app/csm" run "$repo/config/scenes/yade-biaxial.yaml" --out "$out" \
    --set "preparation.cache=$ve" --set loading.final_axial_strain=0.003 > "$work/log" 2>&1 ||
    fail "csm run of $1 failed: $(tail -3 "$work/log")"
  awk -v b="$1" '{printf "%s %.2f %.2f\n", b, $1 + $2, $3}' "$work/time"
  rm -rf "$out"
}

if [ "$mode" == scene ]; then
  ve=${VE:-$work/yade-biaxial-ve.h5}
  if [ ! -e "$ve" ]; then
    "${builds[0]}/comm/app/csm" prepare "$repo/config/scenes/yade-biaxial.yaml" --out "$ve" \
      --set dem.hold_window=10 --set dem.stress_tolerance=1e-4 --set dem.force_tolerance=1e-3 \
      > "$work/prepare.log" 2>&1 || fail "csm prepare failed: $(tail -3 "$work/prepare.log")"
  fi
fi

for r in $(seq "$rounds"); do
  for b in "${builds[@]}"; do "${mode}_round" "$b"; done
done > "$work/rows"

if [ "$mode" == kernel ]; then
  echo "build variant fastest_CPU_ns_per_particle_step ($rounds rounds x $reps runs of $steps steps)"
  sort -k1,2 -k3n "$work/rows" | awk '!seen[$1 " " $2]++'
else
  echo "build least_CPU_s least_wall_s ($rounds rounds, 3 load steps of yade-biaxial.yaml)"
  awk '{if (!($1 in c) || $2 < c[$1]) c[$1] = $2; if (!($1 in w) || $3 < w[$1]) w[$1] = $3}
       END {for (b in c) print b, c[b], w[b]}' "$work/rows" | sort
fi
