#!/bin/bash
# VE throughput of a whole run on 1 and on N ranks (issue 5's 0.9·N target), measured as
# pairs run one after the other so that both halves of a pair see the same machine:
#   efficiency of a pair = (sum of step walls on 1 rank) / (N · sum of step walls on N ranks),
# the step walls read from curve.csv (preparation excluded). Each pair's two curves must be
# identical (the farm is bitwise rank-count independent); a pair that differs stops the script.
#
# Usage: bench/rank_scaling.sh BUILD_DIR OUT_DIR SCENE PAIRS [--set KEY=VALUE ...]
#   BUILD_DIR  a Release build (holds comm/app/csm)
#   OUT_DIR    created; must not exist (nothing is overwritten)
#   SCENE      a scene file, e.g. config/scenes/smoke.yaml
#   PAIRS      how many pairs (1 rank, N ranks, N concurrent 1-rank copies; the order rotates)
# Environment: NP (default 2) ranks of the parallel half.
# Each pair also runs NP one-rank copies at once (the "concurrent" runs): the throughput the
# machine itself gives NP independent processes, T1/T1_concurrent, is the ceiling no farm can
# pass on it (shared caches and memory bandwidth, one clock for all cores); efficiency/ceiling
# is the farm's own share. Prints one line per pair and the median, minimum and maximum of each;
# writes OUT_DIR/pairs.csv and the load average before each run to OUT_DIR/load.txt.
set -euo pipefail

fail() { echo "rank_scaling.sh: $*" >&2; exit 2; }

[ $# -ge 4 ] || fail "usage: rank_scaling.sh BUILD_DIR OUT_DIR SCENE PAIRS [--set KEY=VALUE ...]"
csm=$(realpath "$1")/comm/app/csm
out=$2
scene=$3
pairs=$4
shift 4
np=${NP:-2}
python=/usr/bin/python3
[ -x "$csm" ] || fail "$csm not found: build the csm target first"
[ -r "$scene" ] || fail "scene $scene not readable"
[[ "$pairs" =~ ^[1-9][0-9]*$ ]] || fail "PAIRS must be a positive integer, got '$pairs'"
[[ "$np" =~ ^[2-9][0-9]*$ ]] || fail "NP must be an integer of at least 2, got '$np'"
[ -e "$out" ] && fail "$out exists; give a new OUT_DIR"
mkdir -p "$out"
out=$(realpath "$out")
launcher=(mpirun --oversubscribe -np "$np")
[ "$(id -u)" -ne 0 ] || launcher=(mpirun --allow-run-as-root --oversubscribe -np "$np")

step_walls() { "$python" -c '
import csv, sys
print(repr(sum(float(r["wall_s"]) for r in csv.DictReader(open(sys.argv[1])))))' "$1"; }

extra=("$@")

# One run of the scene on RANKS ranks into DIR (its log beside it).
run_scene() {
  local ranks=$1 dir=$2
  echo "$dir $(date -Is) $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/load.txt"
  if [ "$ranks" -eq 1 ]; then
    "$csm" run "$scene" --out "$dir" "${extra[@]}" > "$dir.log" 2>&1
  else
    "${launcher[@]}" "$csm" run "$scene" --out "$dir" "${extra[@]}" > "$dir.log" 2>&1
  fi || fail "run in $dir failed, see $dir.log"
}

# NP one-rank runs at once: what the machine gives independent processes on NP cores (its
# shared caches, memory bandwidth and clock), the ceiling of any farm's efficiency.
run_concurrent() {
  local k=$1 c pids=()
  for c in $(seq "$np"); do
    run_scene 1 "$out/pair$k-copy$c" & pids+=($!)
  done
  for c in "${pids[@]}"; do wait "$c" || fail "a concurrent copy of pair $k failed"; done
}

same_curve() {  # same_curve A B: the curves agree in every column but wall_s
  cut -d, -f1-8,10- "$1" | cmp -s - <(cut -d, -f1-8,10- "$2")
}

echo "pair,serial_s,parallel_s,concurrent_s,efficiency,ceiling,farm_share" > "$out/pairs.csv"
for k in $(seq "$pairs"); do
  # The order rotates, so no kind of run always meets the machine first or last.
  case $((k % 3)) in
    1) order=(serial parallel concurrent) ;;
    2) order=(parallel concurrent serial) ;;
    0) order=(concurrent serial parallel) ;;
  esac
  for kind in "${order[@]}"; do
    case $kind in
      serial) run_scene 1 "$out/pair$k-np1" ;;
      parallel) run_scene "$np" "$out/pair$k-np$np" ;;
      concurrent) run_concurrent "$k" ;;
    esac
  done
  serial=$out/pair$k-np1/curve.csv
  same_curve "$serial" "$out/pair$k-np$np/curve.csv" ||
    fail "pair $k: curve.csv differs between 1 and $np ranks (columns but wall_s)"
  concurrent=0
  for c in $(seq "$np"); do
    same_curve "$serial" "$out/pair$k-copy$c/curve.csv" || fail "pair $k: copy $c differs"
    concurrent=$("$python" -c 'import sys; print(max(float(sys.argv[1]), float(sys.argv[2])))' \
      "$concurrent" "$(step_walls "$out/pair$k-copy$c/curve.csv")")
  done
  "$python" -c '
import sys
k, t1, tn, tc, n = sys.argv[1:]
t1, tn, tc, n = float(t1), float(tn), float(tc), int(n)
efficiency, ceiling = t1 / (n * tn), t1 / tc
print(f"{k},{t1:.4f},{tn:.4f},{tc:.4f},{efficiency:.4f},{ceiling:.4f},{efficiency / ceiling:.4f}")' \
    "$k" "$(step_walls "$serial")" "$(step_walls "$out/pair$k-np$np/curve.csv")" "$concurrent" \
    "$np" | tee -a "$out/pairs.csv"
done
"$python" -c '
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for key, what in (("efficiency", "efficiency T1/(N*TN)"),
                  ("ceiling", "machine ceiling T1/T1_concurrent"),
                  ("farm_share", "efficiency / ceiling")):
    v = [float(r[key]) for r in rows]
    print(f"{what} over {len(v)} pairs: median {statistics.median(v):.3f}, "
          f"min {min(v):.3f}, max {max(v):.3f}")' "$out/pairs.csv"
