#!/bin/bash
# The restart-after-the-band study on a cluster: the compression test to 3 %, then a restart
# from its last checkpoint with other settings (default: tangent.kind=contact) to 7 % in a
# second folder. Each part resumes from its own latest checkpoint when the job is requeued.
#   sbatch jobs/slurm/restart-after-band.sbatch [OUT_DIR] [--set key=value ...]
#SBATCH --job-name=csm-restart-after-band
#SBATCH --ntasks=32
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --signal=B:USR1@600
#SBATCH --output=%x-%j.out
source "${CSM_TOP:-$SLURM_SUBMIT_DIR}/jobs/slurm/slurm-common.sh"
out=${1:-$CSM_TOP/out/restart-after-band}
shift $(( $# > 0 ? 1 : 0 ))
changes=("$@")
[ ${#changes[@]} -gt 0 ] || changes=(--set tangent.kind=contact)
first="$out/to-3-percent"
second="$out/restarted"
scene="$CSM_SCENES/fbs02-compression.yaml"
require_csm
requeue_on_warning
if [ ! -e "$first/done" ]; then
  run_or_resume "$scene" "$first" "" --set loading.final_axial_strain=0.03 --set checkpoint.every=5
  touch "$first/done"
fi
start=$(latest_checkpoint "$first")
[ -n "$start" ] || { echo "job: $first holds no checkpoint to restart from" >&2; exit 1; }
run_or_resume "$scene" "$second" "$start" --set loading.final_axial_strain=0.07 \
  --set checkpoint.every=5 "${changes[@]}"
"$CSM_TOOLS/report" "$first" "$second" --out "$out/post" --paper compression
