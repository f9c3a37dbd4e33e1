#!/bin/bash
# The paper's biaxial extension (top platen pulled up, sigma3 = 7 MPa) on this machine, then its
# report. Past the tensile peak the run continues into OUT_DIR-post-peak with the peers'
# acceptance test (run_through_softening in common.sh); the report shows both parts.
#   usage: jobs/fbs02-extension.sh [OUT_DIR] [--set key=value ...]   (NP ranks, default 2)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/fbs02-extension}
shift $(( $# > 0 ? 1 : 0 ))
require_csm
run_through_softening "$CSM_SCENES/fbs02-extension.yaml" "$out" "$@"
"$CSM_TOOLS/report" "${RUNS[@]}" --out "$out/post"
echo "job: report at $out/post/report.html"
