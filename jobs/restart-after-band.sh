#!/bin/bash
# Run the compression test to 3 % axial strain (the band has formed), then restart from the last
# checkpoint of that run with other settings (by default the cheap contact tangent) up to 7 %,
# into a second folder so that the first run stays as it was. Reports of both runs.
#   usage: jobs/restart-after-band.sh [OUT_DIR] [--set key=value ...]   (NP ranks, default 2)
#   the --set options apply to the restarted part only (default: tangent.kind=contact).
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/restart-after-band}
shift $(( $# > 0 ? 1 : 0 ))
changes=("$@")
[ ${#changes[@]} -gt 0 ] || changes=(--set tangent.kind=contact)
require_csm
first="$out/to-3-percent"
second="$out/restarted"
require_fresh "$first"
require_fresh "$second"
mpi_launch "$CSM_BIN" run "$CSM_SCENES/fbs02-compression.yaml" --out "$first" \
  --set loading.final_axial_strain=0.03 --set checkpoint.every=5
checkpoint=$(latest_checkpoint "$first")
if [ -z "$checkpoint" ]; then
  echo "job: $first holds no checkpoint_*.h5 to restart from" >&2
  exit 1
fi
echo "job: restarting from $checkpoint with ${changes[*]}"
mpi_launch "$CSM_BIN" run "$CSM_SCENES/fbs02-compression.yaml" --out "$second" \
  --restart "$checkpoint" --set loading.final_axial_strain=0.07 "${changes[@]}"
"$CSM_TOOLS/report" "$first" "$second" --out "$out/post" --paper compression
echo "job: report at $out/post/report.html"
