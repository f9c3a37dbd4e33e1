#!/bin/bash
# The paper's biaxial compression of Fontainebleau sandstone FBS02 (sigma3 = 7 MPa, 5 x 10 Q8,
# 400-grain VEs) as committed, on this machine, then its report with the paper's curve
# overlaid. Every row is in equilibrium (the scene follows its path by the lateral expansion);
# a run that stops early (csm exit 1, with a checkpoint) still gets its report, and the job
# exits with csm's status.
#   usage: jobs/fbs02-compression.sh [OUT_DIR] [--set key=value ...]   (NP ranks, default 2)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/fbs02-compression}
shift $(( $# > 0 ? 1 : 0 ))
require_csm
require_fresh "$out"
status=0
may_stop mpi_launch "$CSM_BIN" run "$CSM_SCENES/fbs02-compression.yaml" --out "$out" "$@" || status=$?
"$CSM_TOOLS/report" "$out" --out "$out/post" --paper compression
echo "job: report at $out/post/report.html"
exit "$status"
