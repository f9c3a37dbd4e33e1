#!/bin/bash
# Biaxial compression at sigma3 = 2, 7 and 12 MPa of one material (VEs prepared and bonded at
# the scene's sigma0 = 7 MPa, then consolidated to each sigma3 by csm run), then the
# Mohr-Coulomb fit of the three peaks and a study report of the three runs.
#   usage: jobs/confinement-sweep.sh [OUT_DIR] [--set key=value ...]   (NP ranks, default 2)
#   SIGMA3_MPA="2 7 12" chooses the confinements, SCENE the scene (default the paper's
#   config/scenes/fbs02-compression.yaml; docs/tutorial.md sweeps the small band scene).
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/confinement-sweep}
shift $(( $# > 0 ? 1 : 0 ))
require_csm
runs=()
for mpa in ${SIGMA3_MPA:-2 7 12}; do
  run="$out/sigma3-${mpa}MPa"
  require_fresh "$run"
  pa="${mpa}e6"
  # A run that stops (exit 1: a load step below min_increment, with a checkpoint) still has
  # its peak; the sweep goes on. Bad input (exit 2) stops the sweep.
  may_stop mpi_launch "$CSM_BIN" run "${SCENE:-$CSM_SCENES/fbs02-compression.yaml}" --out "$run" \
    --set "loading.confining_pressure=$pa" "$@" ||
    echo "job: the run at $mpa MPa stopped early; its peak is used" >&2
  runs+=("$run")
done
"$CSM_TOOLS/mohr_coulomb" "${runs[@]}" --out "$out/post"
"$CSM_TOOLS/report" "${runs[@]}" --out "$out/post"
echo "job: c and phi in $out/post/mohr_coulomb.json, report at $out/post/report.html"
