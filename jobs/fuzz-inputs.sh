#!/bin/bash
# The hostile-input campaign at length (issue 37): every variant tests/faults/hostile_inputs.py
# writes of the five kinds of files csm reads (checkpoints, prepared-VE caches, fields.h5,
# scenes, path files), each read by its reader on one rank under a 1 GiB address-space limit and
# a 10 s time limit. Prints the verdicts per kind (the table of docs/RELIABILITY.md "Hostile
# files") into OUT_DIR/campaign.txt and OUT_DIR/verdicts.json; every failed variant keeps its
# folder under OUT_DIR. All 3889 variants take about an hour and a half on two shared cores;
# SAMPLE=250 (spread over each kind's list) about 25 minutes.
#   usage: jobs/fuzz-inputs.sh [OUT_DIR]    SAMPLE=N (variants per kind, default all)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/fuzz-inputs}
require_csm
rm -rf "$out"
mkdir -p "$out"
sample=()
[ -z "${SAMPLE:-}" ] || sample=(--sample "$SAMPLE")
{
  echo "# jobs/fuzz-inputs.sh on $(hostname), $(nproc) cores, $(date -u +%FT%TZ), $(git -C "$CSM_TOP" rev-parse --short HEAD)"
  time /usr/bin/python3 "$CSM_TOP/tests/faults/hostile_inputs.py" "$CSM_BIN" "$CSM_TOOLS/fields" "$out" \
    --json "$out/verdicts.json" "${sample[@]}"
} 2>&1 | tee "$out/campaign.txt"
