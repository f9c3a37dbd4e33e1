#!/bin/bash
# The paper's biaxial extension (top platen pulled up, sigma3 = 7 MPa) as committed, on this
# machine, then its report. Every row is in equilibrium; a run that stops early (csm exit 1,
# with a checkpoint) still gets its report, and the job exits with csm's status.
#   usage: jobs/fbs02-extension.sh [OUT_DIR] [--set key=value ...]   (NP ranks, default 2)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/fbs02-extension}
shift $(( $# > 0 ? 1 : 0 ))
require_csm
require_fresh "$out"
status=0
may_stop mpi_launch "$CSM_BIN" run "$CSM_SCENES/fbs02-extension.yaml" --out "$out" "$@" || status=$?
"$CSM_TOOLS/report" "$out" --out "$out/post"
echo "job: report at $out/post/report.html"
exit "$status"
