#!/bin/bash
# The demo (tools/setup.sh demo): the paper's biaxial compression of FBS02 as committed
# (config/scenes/fbs02-compression.yaml) on NP ranks (default 2), its VEs prepared once by
# `csm prepare` and reused from the cache by later demos, then its report with the paper's
# reference. csm prints a progress line per load step with the time left. A run that stops
# before the scene's final strain (csm exit 1, with a checkpoint) still gets its report, which
# says where the run stopped; the job says so too and exits with csm's status. The last line
# printed is the path of report.html.
#   usage: jobs/demo.sh [OUT_DIR]
#   CSM_VE_CACHE  prepared VEs (default: out/cache/fbs02-compression-<hash of the scene file>.h5,
#                 so an edited scene is prepared afresh)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/demo}
scene=$CSM_SCENES/fbs02-compression.yaml
cache=${CSM_VE_CACHE:-$CSM_TOP/out/cache/fbs02-compression-$(sha256sum "$scene" | cut -c1-12).h5}
require_csm
require_fresh "$out"
if [ -e "$cache" ]; then
  echo "demo: the prepared VEs of $cache"
else
  echo "demo: preparing the VEs into $cache (once: later demos reuse it)"
  mkdir -p "$(dirname "$cache")"
  "$CSM_BIN" prepare "$scene" --out "$cache"
fi
echo "demo: csm run $scene on ${NP:-2} ranks into $out"
record_run "$out" mpi_launch "$CSM_BIN" run "$scene" --out "$out" --set "preparation.cache=$cache"
[ -e "$out/curve.csv" ] || { echo "demo: csm ended (exit $RUN_STATUS) without a curve" >&2; exit "$RUN_STATUS"; }
"$CSM_TOOLS/report" "$out" --out "$out/post" --paper compression
reached=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "axial_strain") c = i; next }
  { e = $c < 0 ? -$c : $c } END { printf "%.4g %%", 100 * e }' "$out/curve.csv")
wall=$(sed -n 's/^elapsed_s=//p' "$out/status.txt")
if [ "$RUN_STATUS" -eq 0 ]; then
  echo "demo: completed to $reached axial strain in $wall s"
else
  echo "demo: THE RUN STOPPED EARLY (csm exit $RUN_STATUS) at $reached axial strain, after $wall s;" \
    "the report shows what it reached. csm: $(tail -n 1 "$out/log.txt")"
fi
echo "$out/post/report.html"
exit "$RUN_STATUS"
