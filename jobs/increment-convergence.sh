#!/bin/bash
# The halving check (issue 33): csm run of a scene as it is into OUT/base and with every load
# increment bound halved into OUT/halved, one after the other on NP ranks, from one preparation
# of the VEs; then tools/check_equilibrium on both and tools/increment_convergence, whose table
# (OUT/post/increment_convergence.md) it prints. The bounds halved are solver.initial_increment,
# solver.max_increment and path.max_increment, plus HALVE_KEYS, each at half its value in the
# resolved scene (csm check with EXTRA). Exit 0 when both runs completed, both passed
# check_equilibrium and every checked figure passed; 1 otherwise (the table says which); 2 on
# bad input or an existing OUT.
#   usage: jobs/increment-convergence.sh OUT
#   SCENE         scene file (default config/scenes/fbs02-compression.yaml)
#   NP            MPI ranks of each run (default 2)
#   EXTRA         overrides of both runs, key=value separated by blanks ("--set" words skipped)
#   HALVE_KEYS    more bounds to halve (blank-separated keys), e.g. a new rule's
#   CSM_VE_CACHE  prepared VEs (default: out/cache/<scene name>-<hash of the scene file and
#                 EXTRA>.h5; without EXTRA the file jobs/demo.sh prepares for the same scene)
#   RESUME=1      continue the runs of OUT (a fresh start when there is no OUT) made with the
#                 same settings (OUT/settings.txt): a run that ended (exit 0, or 1: stopped
#                 below min_increment, which the same settings repeat) is kept, one interrupted
#                 is restarted from its newest checkpoint (--restart; its earlier status, if
#                 any, goes to RUN/resumed.txt), one not started is started
source "$(dirname "$0")/common.sh"
if [ $# -ne 1 ]; then
  echo "usage: jobs/increment-convergence.sh OUT   (SCENE, NP, EXTRA, HALVE_KEYS, RESUME=1)" >&2
  exit 2
fi
out=$1
scene=${SCENE:-$CSM_SCENES/fbs02-compression.yaml}
[ -f "$scene" ] || { echo "job: SCENE: no scene file $scene" >&2; exit 2; }
if [ -z "${RESUME:-}" ] && [ -e "$out" ]; then
  echo "job: $out already exists; choose another folder, or RESUME=1 to continue its runs" >&2
  exit 2
fi
require_csm

extra=()
for word in ${EXTRA:-}; do
  [ "$word" != --set ] || continue
  [[ $word == ?*=* ]] || { echo "job: EXTRA: '$word' is not key=value" >&2; exit 2; }
  if [ "${word%%=*}" = preparation.cache ]; then
    echo "job: EXTRA sets preparation.cache; give the prepared VEs as CSM_VE_CACHE" >&2
    exit 2
  fi
  extra+=("$word")
done
keys=()
for key in solver.initial_increment solver.max_increment path.max_increment ${HALVE_KEYS:-}; do
  [[ " ${keys[*]} " == *" $key "* ]] || keys+=("$key")
done

# set_flags K=V...: the words of csm's --set options.
set_flags() {
  local change
  for change in "$@"; do printf '%s\n%s\n' --set "$change"; done
}

# resolve FILE K=V...: the resolved scene with these overrides into FILE (csm check's refusal
# ends the job with exit 2).
resolve() {
  local file=$1 status=0
  shift
  mapfile -t flags < <(set_flags "$@")
  "$CSM_BIN" check "$scene" "${flags[@]}" > "$file" || status=$?
  [ "$status" -eq 0 ] || { echo "job: csm check refused the scene (exit $status)" >&2; exit 2; }
}

# halved FILE KEY...: KEY=half its value in the resolved scene FILE, one a line.
halved() {
  /usr/bin/python3 - "$@" <<'PY'
import sys
import yaml

scene = yaml.safe_load(open(sys.argv[1], encoding="utf-8"))
for key in sys.argv[2:]:
    node = scene
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            sys.exit(print(f"job: HALVE_KEYS: the resolved scene has no key {key}",
                           file=sys.stderr) or 2)
        node = node[part]
    try:  # PyYAML reads 1e-06 (no dot) as a string
        value = float(node) if isinstance(node, (int, float, str)) and node is not True \
            and node is not False else None
    except ValueError:
        value = None
    if value is None:
        sys.exit(print(f"job: {key} is {node!r} in the resolved scene, not a number to halve",
                       file=sys.stderr) or 2)
    print(f"{key}={value / 2!r}")
PY
}

# scene_value FILE KEY: a value of a resolved scene.
scene_value() {
  /usr/bin/python3 -c 'import sys, yaml
node = yaml.safe_load(open(sys.argv[1], encoding="utf-8"))
for part in sys.argv[2].split("."):
    node = node[part]
print(node)' "$1" "$2"
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
resolve "$work/base.yaml" "${extra[@]}"
mapfile -t halvings < <(halved "$work/base.yaml" "${keys[@]}" || echo FAILED)
[ ${#halvings[@]} -gt 0 ] && [ "${halvings[-1]}" != FAILED ] || exit 2
halved_extra=()
for change in "${extra[@]}"; do
  [[ " ${keys[*]} " == *" ${change%%=*} "* ]] || halved_extra+=("$change")
done
halved_sets=("${halved_extra[@]}" "${halvings[@]}")
resolve "$work/halved.yaml" "${halved_sets[@]}"

settings() {
  echo "scene=$scene"
  echo "scene_sha1=$(sha1sum "$scene" | cut -d' ' -f1)"
  echo "np=${NP:-2}"
  printf 'base=%s\n' "${extra[@]}"
  printf 'halved=%s\n' "${halved_sets[@]}"
}
if [ -n "${RESUME:-}" ] && [ -e "$out" ]; then
  if ! diff -q <(settings) "$out/settings.txt" > /dev/null 2>&1; then
    echo "job: RESUME: $out/settings.txt is missing or differs from the scene, NP and EXTRA now" >&2
    exit 2
  fi
else
  mkdir -p "$out"
  settings > "$out/settings.txt"
  cp "$work/base.yaml" "$out/base.yaml"
  cp "$work/halved.yaml" "$out/halved.yaml"
fi

digest=$( (cat "$scene"; [ ${#extra[@]} -eq 0 ] || printf '%s\n' "${extra[@]}") | sha256sum)
digest=${digest:0:12}
cache=${CSM_VE_CACHE:-$CSM_TOP/out/cache/$(basename "$scene" .yaml)-$digest.h5}
if [ -e "$cache" ]; then
  echo "job: the prepared VEs of $cache"
else
  echo "job: preparing the VEs into $cache"
  mkdir -p "$(dirname "$cache")"
  mapfile -t flags < <(set_flags "${extra[@]}")
  "$CSM_BIN" prepare "$scene" "${flags[@]}" --out "$cache"
fi

# run_twin NAME K=V...: csm run into OUT/NAME with these overrides and the cache (under
# RESUME: kept when it ended, restarted from its newest checkpoint when interrupted).
run_twin() {
  local name=$1 dir=$out/$1 restart=() checkpoint
  shift
  if [ -n "${RESUME:-}" ] && [ -e "$dir/curve.csv" ]; then
    local code
    code=$(sed -n 's/^exit_status=//p' "$dir/status.txt" 2>/dev/null || true)
    if [ "$code" = 0 ] || [ "$code" = 1 ]; then
      echo "job: $name ended before (exit $code), kept"
      return 0
    fi
    checkpoint=$(latest_checkpoint "$dir")
    if [ -z "$checkpoint" ]; then
      echo "job: RESUME: $dir has no checkpoint to continue from" >&2
      exit 2
    fi
    [ ! -f "$dir/status.txt" ] || cat "$dir/status.txt" >> "$dir/resumed.txt"
    echo "restart=$checkpoint" >> "$dir/resumed.txt"
    restart=(--restart "$checkpoint")
  fi
  mapfile -t flags < <(set_flags "$@" "preparation.cache=$cache")
  echo "job: $name: csm run $scene ${restart[*]} ${flags[*]} on ${NP:-2} ranks into $dir"
  record_run "$dir" mpi_launch "$CSM_BIN" run "$scene" --out "$dir" "${restart[@]}" "${flags[@]}"
  [ "$RUN_STATUS" -ne 2 ] || { echo "job: csm refused the $name run (exit 2)" >&2; exit 2; }
  echo "job: $name: csm exit $RUN_STATUS"
}
run_twin base "${extra[@]}"
run_twin halved "${halved_sets[@]}"

verdict=0
for name in base halved; do
  dir=$out/$name
  code=$(sed -n 's/^exit_status=//p' "$dir/status.txt" 2>/dev/null || true)
  [ "$code" = 0 ] || { echo "job: the $name run did not complete (exit ${code:-none})"; verdict=1; }
  [ -e "$dir/curve.csv" ] || continue
  mkdir -p "$dir/post"
  status=0
  "$CSM_TOOLS/check_equilibrium" "$dir" --out "$dir/post" \
    --rtol "$(scene_value "$out/$name.yaml" solver.residual_rtol)" \
    --atol "$(scene_value "$out/$name.yaml" solver.residual_atol)" \
    > "$dir/post/check_equilibrium.txt" 2>&1 || status=$?
  found=$(grep "^check_equilibrium" "$dir/post/check_equilibrium.txt" | tail -n 1 || true)
  echo "job: $name: $found (exit $status)"
  [ "$status" -eq 0 ] || verdict=1
done
for name in base halved; do
  if [ ! -e "$out/$name/curve.csv" ]; then
    echo "job: the $name run wrote no curve.csv: nothing to compare" >&2
    exit 1
  fi
done
status=0
"$CSM_TOOLS/increment_convergence" "$out/base" "$out/halved" --names base halved \
  --out "$out/post" > /dev/null || status=$?
[ "$status" -ne 2 ] || exit 2
[ "$status" -eq 0 ] || verdict=1
cat "$out/post/increment_convergence.md"
echo "job: table at $out/post/increment_convergence.md (exit $verdict)"
exit "$verdict"
