#!/bin/bash
# The fault campaign at length, on the 19-step variant of the smoke scene that the CI runs with
# 5 kills: KILLS whole-job SIGKILLs at random moments (the first inside a checkpoint write),
# each restarted on another rank count, one worker SIGKILL, every dataset of a checkpoint
# damaged in turn, and a VE that throws and one that answers NaN. Every outcome goes into
# OUT_DIR/campaign.txt, the figures of docs/RELIABILITY.md.
#   usage: jobs/fault-campaign.sh [OUT_DIR]    KILLS (default 30), FAULT_SEED (default: clock)
source "$(dirname "$0")/common.sh"
out=${1:-$CSM_TOP/out/fault-campaign}
require_csm
faults=$CSM_TOP/tests/faults
scene=$CSM_SCENES/smoke.yaml
launcher=(mpirun --oversubscribe)
[ "$(id -u)" -ne 0 ] || launcher+=(--allow-run-as-root)
rm -rf "$out"
mkdir -p "$out"
{
  echo "# jobs/fault-campaign.sh on $(hostname), $(nproc) cores, $(date -u +%FT%TZ), $(git -C "$CSM_TOP" rev-parse --short HEAD)"
  time "$faults/kill_campaign.sh" "${launcher[@]}" -- "$CSM_BIN" "$scene" "$out/kills" "${KILLS:-30}" \
    --set solver.initial_increment=2.5e-4 --set solver.max_increment=2.5e-4 --set checkpoint.every=1
  time "$faults/flip_datasets.py" checkpoint "$CSM_BIN" "$scene" "$out/kills/reference/checkpoint_0010.h5" \
    "$out/flips"
  "$faults/flip_datasets.py" fields "$CSM_TOOLS/fields" "$out/kills/reference" "$out/flipped_fields"
  NP=2 mpi_launch "$CSM_BIN" run "$scene" --out "$out/smoke" > "$out/smoke.log" 2>&1
  for kind in throw nan; do
    "$faults/ve_failure.sh" "${launcher[@]}" -- "$kind" 2 "$CSM_BIN" "$scene" "$out/ve_$kind" "$out/smoke" |
      tail -n 2 | sed "s/^/ve_$kind: /"
  done
} 2>&1 | grep --line-buffered -v ' Killed  *setsid' | tee "$out/campaign.txt"
