#!/bin/bash
# The paper's biaxial extension (FBS02, sigma3 = 7 MPa) on a cluster; requeued jobs resume from
# the latest checkpoint in the output folder. Submit from the repository top:
#   sbatch jobs/slurm/fbs02-extension.sbatch [OUT_DIR]
#SBATCH --job-name=csm-fbs02-extension
#SBATCH --ntasks=32
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --signal=B:USR1@600
#SBATCH --output=%x-%j.out
source "${CSM_TOP:-$SLURM_SUBMIT_DIR}/jobs/slurm/slurm-common.sh"
out=${1:-$CSM_TOP/out/fbs02-extension}
require_csm
requeue_on_warning
run_or_resume "$CSM_SCENES/fbs02-extension.yaml" "$out" "" --set checkpoint.every=5
"$CSM_TOOLS/report" "$out"
