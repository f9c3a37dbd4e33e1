# Shared by the SLURM templates (sourced): run a scene into a folder, or, when the job was
# requeued (preempted, timed out, node failure), continue from the folder's latest checkpoint.
# Submit from the repository top (sbatch copies the script away, so it finds the repository
# through SLURM_SUBMIT_DIR, or CSM_TOP when set).
source "${CSM_TOP:-$SLURM_SUBMIT_DIR}/jobs/common.sh"

# On the warning signal that --signal=B:USR1@... sends before the time limit, put the job back
# in the queue; the next start resumes from the latest checkpoint.
requeue_on_warning() {
  trap 'echo "job: time limit near, requeueing $SLURM_JOB_ID"; scontrol requeue "$SLURM_JOB_ID"' USR1
}

# run_or_resume SCENE OUT FROM [csm options...]: continue OUT from its latest checkpoint when it
# has one (a requeued job), else start from checkpoint FROM (another run's), else a fresh run.
# srun runs in the background so that bash can take the USR1 trap while it works.
run_or_resume() {
  local scene=$1 out=$2 from=$3
  shift 3
  local restart=() checkpoint
  checkpoint=$(latest_checkpoint "$out")
  if [ -n "$checkpoint" ]; then
    echo "job: resuming $out from $checkpoint (restart ${SLURM_RESTART_COUNT:-0})"
    restart=(--restart "$checkpoint")
  elif [ -e "$out/curve.csv" ]; then
    echo "job: $out holds a run without checkpoint; refusing to start over it" >&2
    exit 2
  elif [ -n "$from" ]; then
    restart=(--restart "$from")
  fi
  srun "$CSM_BIN" run "$scene" --out "$out" "${restart[@]}" "$@" &
  local pid=$! status
  # wait returns early (status > 128) when the USR1 trap runs: wait again for srun itself.
  while true; do
    wait "$pid" && return 0
    status=$?
    kill -0 "$pid" 2>/dev/null || return "$status"
  done
}
