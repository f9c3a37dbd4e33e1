#!/bin/bash
# The paper's biaxial extension (top platen pulled up, sigma3 = 7 MPa) on this machine, then its
# report.
#   usage: jobs/fbs02-extension.sh [OUT_DIR] [--set key=value ...]   (NP ranks, default 2)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/fbs02-extension}
shift $(( $# > 0 ? 1 : 0 ))
require_csm
require_fresh "$out"
mpi_launch "$CSM_BIN" run "$CSM_SCENES/fbs02-extension.yaml" --out "$out" "$@"
"$CSM_TOOLS/report" "$out"
echo "job: report at $out/post/report.html"
