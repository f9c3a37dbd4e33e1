#!/bin/bash
# The paper's biaxial compression of Fontainebleau sandstone FBS02 (sigma3 = 7 MPa, 5 x 10 Q8,
# 400-grain VEs) on this machine, then its report with the paper's curve overlaid. Past the
# brittle peak the run continues into OUT_DIR-post-peak with the peers' acceptance test
# (run_through_softening in common.sh); the report shows both parts.
#   usage: jobs/fbs02-compression.sh [OUT_DIR] [--set key=value ...]   (NP ranks, default 2)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/fbs02-compression}
shift $(( $# > 0 ? 1 : 0 ))
require_csm
run_through_softening "$CSM_SCENES/fbs02-compression.yaml" "$out" "$@"
"$CSM_TOOLS/report" "${RUNS[@]}" --out "$out/post" --paper compression
echo "job: report at $out/post/report.html"
