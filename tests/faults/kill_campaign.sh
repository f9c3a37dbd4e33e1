#!/bin/bash
# A fault-injection campaign on one scene. KILLS times, the whole job gets SIGKILL at a random
# moment of a run (the first time inside a checkpoint write, which CSM_PAUSE_IN_CHECKPOINT holds
# open between the temporary file and its rename); each killed run restarts from its newest
# checkpoint on another rank count. Then one worker rank gets SIGKILL. Asserts that every kill
# hit a live run with a step left, that no checkpoint is ever damaged, that a killed worker
# ends the job within 30 s, and that every restarted run ends with the curve and fields of the
# uninterrupted run bit for bit (timings excluded). One line per fault, then a summary.
# Usage: kill_campaign.sh MPIEXEC... -- CSM SCENE WORK KILLS [--set key=value ...]
# FAULT_SEED fixes the random moments and rank counts (default: from the clock; printed).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
csm=$1 scene=$2 work=$3 kills=$4
shift 4
sets=("$@")
seed=${FAULT_SEED:-$(($(date +%s) % 32768))}
RANDOM=$seed
rm -rf "$work"
mkdir -p "$work"
# Prepared VEs from a cache, so that the kills fall in the load steps rather than the preparation.
"$csm" prepare "$scene" --out "$work/ve.h5" > "$work/prepare.log" 2>&1
sets+=(--set "preparation.cache=$work/ve.h5")
echo "fault campaign $(date -u +%FT%TZ): seed $seed, $kills job kills and 1 worker kill, $scene ${sets[*]}"

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
rows() { [ -s "$1/curve.csv" ] && echo $(($(wc -l < "$1/curve.csv") - 1)) || echo 0; }
step_of() { basename "$1" .h5 | sed 's/checkpoint_0*//; s/^$/0/'; }

# Starts csm in a session of its own; sets $job, the session id. mpirun gives every rank a
# process group of its own, so the session is what holds the whole job.
start_job() {
  local np=$1 out=$2
  shift 2
  setsid "${mpi[@]}" -np "$np" "$csm" run "$scene" --out "$out" "${sets[@]}" "$@" >> "$out.log" 2>&1 &
  job=$!
}

# Processes of the job's session that are still running (zombies aside).
live_in_job() { ps -s "$job" -o stat= 2>/dev/null | grep -vc '^Z' || true; }

# SIGKILL to every process of the job at once; returns 1 unless it was alive then (killed,
# not exited by itself). Fails if a rank outlives the kill by 5 s.
kill_job() {
  pkill -KILL -s "$job" || return 1
  local status=0
  wait "$job" 2>/dev/null || status=$?
  [ "$status" -eq 137 ] || return 1
  for _ in $(seq 50); do
    [ "$(live_in_job)" -eq 0 ] && return 0
    sleep 0.1
  done
  echo "FAIL: ranks survived the SIGKILL of the job" >&2
  exit 1
}

# Restarts RUN from its newest checkpoint (a fresh run if it has none) on NP ranks and compares
# its curve and fields with the reference; prints what was restarted and adds the steps
# computed again to $lost.
restart_and_compare() {
  local run=$1 np=$2 done_rows=$3 newest from=0
  mkdir -p "$run"  # a kill during the start may come before csm made the folder
  "$here/check_checkpoints.py" "$run" > "$run.check" || { cat "$run.check" >&2; exit 1; }
  newest=$(find "$run" -maxdepth 1 -name 'checkpoint_*.h5' | sort -V | tail -n 1)
  if [ -n "$newest" ]; then
    from=$(step_of "$newest")
    restart=(--restart "$newest")
  else
    rm -rf "$run"
    restart=()
  fi
  "${mpi[@]}" -np "$np" "$csm" run "$scene" --out "$run" "${sets[@]}" "${restart[@]}" >> "$run.log" 2>&1 ||
    { echo "FAIL: the restart of $run failed (see $run.log)" >&2; exit 1; }
  "$here/../run/same_curve.sh" "$work/reference/curve.csv" "$run/curve.csv" > /dev/null
  "$here/same_fields.py" "$work/reference" "$run" > /dev/null
  echo "  restart on $np ranks from step $from ($(tail -n 1 "$run.check")): curve and fields identical," \
       "$((done_rows - from)) steps computed again"
  lost=$((lost + done_rows - from))
}

t0=$(now)
"${mpi[@]}" -np 2 "$csm" run "$scene" --out "$work/reference" "${sets[@]}" > "$work/reference.log" 2>&1
reference_s=$(elapsed "$t0")
steps=$(rows "$work/reference")
echo "reference: $steps steps in $reference_s s on 2 ranks"

# Waits until RUN's curve has ROWS rows (the job still alive).
await_rows() {
  until [ "$(rows "$1")" -ge "$2" ]; do
    kill -0 "$job" 2>/dev/null || return 1
    sleep 0.02
  done
}

# One whole-job kill: the first inside the write of a random early checkpoint (held open 1 s),
# the others after a random number of steps plus a random part of a step. Returns 1 if the run
# ended, or wrote its last row, before the kill came (a miss on a loaded machine; the caller
# tries again).
kill_once() {
  local i=$1 np=$2 target
  rm -rf "$run" "$run.log"
  if [ "$i" -eq 1 ]; then
    target=$((2 + RANDOM % 4))
    CSM_PAUSE_IN_CHECKPOINT=1 start_job "$np" "$run"
    local tmp
    tmp=$(printf '%s/checkpoint_%04d.h5.tmp' "$run" "$target")
    until [ -e "$tmp" ]; do
      kill -0 "$job" 2>/dev/null || return 1
      sleep 0.02
    done
    sleep 0.5
    moment="inside the write of $(basename "$tmp")"
  else
    target=$((RANDOM % (steps - 1)))
    local delay
    delay=$(awk -v r=$RANDOM -v t="$step_s" 'BEGIN { printf "%.3f", r / 32768 * t }')
    start_job "$np" "$run"
    await_rows "$run" "$target" || return 1
    sleep "$delay"
    moment="$delay s after step $target"
  fi
  kill_job || return 1
  # A kill after the last row (while the run closes its files) leaves nothing to restart.
  [ "$(rows "$run")" -lt "$steps" ]
}

lost=0 misses=0
step_s=$(awk -v t="$(grep -o 'elapsed [0-9.e+-]*' "$work/reference.log" | tail -n 1 | cut -d' ' -f2)" \
  -v n="$steps" 'BEGIN { printf "%.3f", t / n }')
for i in $(seq "$kills"); do
  run=$work/kill$i np=$((2 + RANDOM % 2))
  until kill_once "$i" "$np"; do
    misses=$((misses + 1))
    [ "$misses" -le 3 ] || { echo "FAIL: more than 3 kills came after the run had ended" >&2; exit 1; }
    wait "$job" || true
  done
  done_rows=$(rows "$run")
  echo "kill $i: SIGKILL of the job on $np ranks $moment, $done_rows of $steps steps done"
  restart_and_compare "$run" $((np % 3 + 1)) "$done_rows"
done

# One worker killed: the job must end by itself, fast, with its checkpoints intact.
run=$work/worker
start_job 3 "$run"
await_rows "$run" $((1 + RANDOM % (steps - 2))) || { echo "FAIL: the worker-kill run ended early" >&2; exit 1; }
worker=""
for pid in $(pgrep -s "$job" -x csm); do
  grep -qz '^OMPI_COMM_WORLD_RANK=[12]$' "/proc/$pid/environ" 2>/dev/null && worker=$pid && break
done
[ -n "$worker" ] || { echo "FAIL: no worker rank found (the run ended early?)" >&2; exit 1; }
kill -9 "$worker"
t0=$(now)
deadline=$((SECONDS + 30))
while [ "$(live_in_job)" -gt 0 ] && [ "$SECONDS" -lt "$deadline" ]; do sleep 0.1; done
if [ "$(live_in_job)" -gt 0 ]; then
  pkill -KILL -s "$job"
  echo "FAIL: the job still ran 30 s after a worker was killed" >&2
  exit 1
fi
status=0
wait "$job" || status=$?
[ "$status" -ne 0 ] || { echo "FAIL: the job exited 0 after losing a worker" >&2; exit 1; }
ended_s=$(elapsed "$t0")
done_rows=$(rows "$run")
echo "worker kill: SIGKILL of a worker of 3 ranks after $done_rows of $steps steps; the job ended in" \
     "$ended_s s with status $status"
restart_and_compare "$run" 2 "$done_rows"
echo "summary: $((kills + 1)) faults injected, $((kills + 1)) survived (restarts identical)," \
     "0 checkpoints damaged, $lost steps computed again (all after the newest checkpoint)," \
     "$misses kills missed a finished run and were repeated"
