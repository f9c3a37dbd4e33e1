# Shared by the job scripts (sourced, not run): where csm and the tools are, how to launch MPI,
# and how to find the latest checkpoint of a run folder.
#   CSM_BUILD_DIR  build folder holding comm/app/csm (default: <repo>/build)
#   NP             MPI ranks (default 2)
set -euo pipefail

CSM_TOP=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
CSM_BIN=${CSM_BUILD_DIR:-$CSM_TOP/build}/comm/app/csm
CSM_TOOLS=$CSM_TOP/tools
CSM_SCENES=$CSM_TOP/config/scenes

require_csm() {
  if [ ! -x "$CSM_BIN" ]; then
    echo "job: no csm executable at $CSM_BIN; build it first (tools/setup.sh build) or set CSM_BUILD_DIR" >&2
    exit 2
  fi
}

# mpirun as a user would type it here: root needs --allow-run-as-root, two cores --oversubscribe.
mpi_launch() {
  local launcher=(mpirun --oversubscribe -np "${NP:-2}")
  [ "$(id -u)" -ne 0 ] || launcher=(mpirun --allow-run-as-root --oversubscribe -np "${NP:-2}")
  "${launcher[@]}" "$@"
}

# The newest checkpoint_NNNN.h5 of a folder (by its step number), or nothing.
latest_checkpoint() {
  local found
  found=$(find "$1" -maxdepth 1 -name 'checkpoint_*.h5' 2>/dev/null | sort -V | tail -n 1)
  [ -n "$found" ] && echo "$found"
  return 0
}

# A fresh run refuses a folder that already holds results; say so before csm does.
require_fresh() {
  if [ -e "$1/curve.csv" ]; then
    echo "job: $1 already holds a run (curve.csv); choose another folder or move it away" >&2
    exit 2
  fi
}

# may_stop CMD...: runs CMD and returns its exit status when that is 0 or 1 (csm stopped early
# with a checkpoint: a load step or a VE row below its tolerance, whose results so far count);
# any other status (bad input, a crash) ends the job with that status.
may_stop() {
  local status=0
  "$@" || status=$?
  [ "$status" -le 1 ] || exit "$status"
  return "$status"
}

# record_run DIR CMD...: runs CMD and records how it ended in DIR/status.txt (exit_status=,
# elapsed_s= of the whole command, load_start= and load_end=, the machine's 1-minute load
# average: what tools/tradeoffs and tools/report read; csmtools/outcome.py). A refused input
# (exit 2) leaves no record, as nothing ran. Sets RUN_STATUS to CMD's exit status; returns 0.
record_run() {
  local dir=$1 start load_start elapsed
  shift
  start=$(date +%s.%N)
  load_start=$(cut -d' ' -f1 /proc/loadavg)
  RUN_STATUS=0
  "$@" || RUN_STATUS=$?
  elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  [ "$RUN_STATUS" -ne 2 ] || return 0
  mkdir -p "$dir"
  printf 'exit_status=%d\nelapsed_s=%s\nload_start=%s\nload_end=%s\n' "$RUN_STATUS" "$elapsed" \
    "$load_start" "$(cut -d' ' -f1 /proc/loadavg)" > "$dir/status.txt"
}
