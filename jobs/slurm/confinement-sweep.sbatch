#!/bin/bash
# The confinement sweep on a cluster: one array task per sigma3 (2, 7, 12 MPa), each resumable
# from its latest checkpoint when requeued. The Mohr-Coulomb fit and the study report follow
# in a dependent job (printed at the end of task 0's log):
#   sbatch jobs/slurm/confinement-sweep.sbatch [OUT_DIR]
#   sbatch --dependency=afterok:<array job id> --wrap \
#     "tools/mohr_coulomb OUT/sigma3-* --out OUT/post && tools/report OUT/sigma3-* --out OUT/post"
#SBATCH --job-name=csm-sweep
#SBATCH --array=0-2
#SBATCH --ntasks=32
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --signal=B:USR1@600
#SBATCH --output=%x-%A_%a.out
source "${CSM_TOP:-$SLURM_SUBMIT_DIR}/jobs/slurm/slurm-common.sh"
out=${1:-$CSM_TOP/out/confinement-sweep}
sigma3_mpa=(2 7 12)
mpa=${sigma3_mpa[$SLURM_ARRAY_TASK_ID]}
require_csm
requeue_on_warning
run_or_resume "$CSM_SCENES/fbs02-compression.yaml" "$out/sigma3-${mpa}MPa" "" \
  --set "loading.confining_pressure=${mpa}e6" --set "preparation.pressure=${mpa}e6" \
  --set checkpoint.every=5
