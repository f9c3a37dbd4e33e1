#!/bin/bash
# One whole csm run at an extreme setting (issue 8), on the smoke scene made tiny with --set
# (20-grain VEs, 0.2 % axial strain unless the case says otherwise), with its outcome asserted:
# the exit status, the message of a refusal or a stop, the checkpoint of a stopped run, and no
# NaN or infinity in any output file. docs/EXTREMES.md lists the cases and what they measured.
# Usage: extreme_runs.sh MPIEXEC... -- CSM SCENE OUT_ROOT CASE
set -uo pipefail
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
csm=$1 scene=$2 root=$3 case=$4
here=$(dirname "$0")
out=$root/$case
rm -rf "$out" "$root/$case.h5"
mkdir -p "$root"

fail() { echo "FAIL $case: $*" >&2; exit 1; }

# run STATUS --set...: csm run on 2 ranks into $out ($grains-grain VEs, 20 unless set); asserts
# the exit status, or returns it when STATUS is "any".
run() {
  local want=$1
  shift
  "${mpi[@]}" -np 2 "$csm" run "$scene" --out "$out" --set grains.count="${grains:-20}" "$@" \
    > "$root/$case.stdout" 2> "$root/$case.stderr"
  local got=$?
  cat "$root/$case.stdout" "$root/$case.stderr"
  [ "$want" = any ] && return "$got"
  [ "$got" -eq "$want" ] || fail "exit status $got, expected $want"
}

# expect_message TEXT: the run's stderr (rank 0's report) holds TEXT.
expect_message() {
  grep -qF -- "$1" "$root/$case.stderr" || fail "no message '$1' on stderr"
}

# expect_completed STRAIN: the curve's last row is at the final axial strain STRAIN.
expect_completed() {
  local last
  last=$(tail -n 1 "$out/curve.csv" | cut -d, -f2)
  /usr/bin/python3 -c "import sys; sys.exit(abs($last - $1) > 1e-12)" ||
    fail "curve ends at axial strain $last, not $1"
}

# expect_stopped_with_checkpoint: the run stopped at a step too small, and left the checkpoint
# of its last converged step (the last row of curve.csv) to restart from.
expect_stopped_with_checkpoint() {
  expect_message "fell below min_increment"
  local step
  step=$(tail -n 1 "$out/curve.csv" | cut -d, -f1)
  [ -s "$(printf '%s/checkpoint_%04d.h5' "$out" "$step")" ] || fail "no checkpoint of step $step"
}

# expect_nothing_written: a refusal before any load step leaves no curve, field or checkpoint.
expect_nothing_written() {
  local written
  written=$(find "$out" -name '*.csv' -o -name '*.h5' -o -name '*.vtu' 2>/dev/null)
  [ -z "$written" ] || fail "outputs written by a refused run: $written"
}

expect_finite() { /usr/bin/python3 "$here/check_finite.py" "$out" || fail "non-finite output"; }

case $case in
  pressure_0.5MPa)
    run 0 --set loading.confining_pressure=5e5 --set loading.final_axial_strain=0.002
    expect_completed 0.002 && expect_finite ;;
  pressure_50MPa)
    # residual_atol is absolute (N/m): scaled with σ3 (20 N/m at 7 MPa) it stays above the VE
    # noise, which grows with σ0; at the default 20 N/m it completes in 125 steps after 61 cuts.
    run 0 --set loading.confining_pressure=5e7 --set loading.final_axial_strain=0.002 \
      --set solver.residual_atol=143
    expect_completed 0.002 && expect_finite ;;
  kappa_1e2)
    run 0 --set contact.stiffness_level=1e2 --set loading.final_axial_strain=5e-4
    expect_completed 5e-4 && expect_finite ;;
  kappa_1e5)
    # Elastic range only: at κ = 1e5 the bonds fail at ~2.4e-5 and the run stops there. The DEM
    # steps of a strain grow as √κ: 10× the default inertial number keeps the run at seconds.
    run 0 --set contact.stiffness_level=1e5 --set loading.final_axial_strain=2e-5 \
      --set solver.initial_increment=5e-6 --set solver.max_increment=5e-6 \
      --set dem.max_steps=20000 --set dem.inertial_number=1e-2
    expect_completed 2e-5 && expect_finite ;;
  time_step_beyond_limit)
    # Just at the bound without the rolling springs (0.2209424): their short lever (0.1 μ⟨a⟩)
    # on the smallest of the 20 grains lowers it to 0.220695.
    run 1 --set dem.time_step_factor=0.2209424
    expect_message "time_step_factor 0.220942 is at or beyond the Gear stability limit 0.220695"
    expect_nothing_written ;;
  time_step_beyond_limit_cached)
    # VEs from a cache prepared at the default step: every evaluation refuses, the first load
    # step is cut down to min_increment and the run stops before any output of a step.
    "$csm" prepare "$scene" --out "$root/$case.h5" --set grains.count=20 || fail "csm prepare"
    run 1 --set preparation.cache="$root/$case.h5" --set dem.time_step_factor=0.3
    expect_message "VE did not reach equilibrium: time_step_factor 0.300000 is at or beyond the Gear stability limit 0.220695"
    expect_message "stopped at axial strain 0 after 0 steps"
    expect_finite ;;
  increment_1e-6)
    run 0 --set loading.final_axial_strain=4e-6 --set solver.initial_increment=1e-6 \
      --set solver.max_increment=1e-6
    expect_completed 4e-6 && expect_finite ;;
  increment_1e-2)
    run 0 --set loading.final_axial_strain=0.01 --set solver.initial_increment=1e-2 \
      --set solver.max_increment=1e-2
    expect_completed 0.01 && expect_finite ;;
  ten_grains)
    grains=10 run 0 --set loading.final_axial_strain=0.002
    expect_completed 0.002 && expect_finite ;;
  zero_cohesion)
    # Compacted at 0.35 < μ = 0.5: the friction search would pick 0.556 for 20 grains, and the
    # cohesionless VE would relax to 5.3 MPa (refused, as in frictionless_unjammed_refused).
    run 0 --set contact.normal_strength=1e-9 --set contact.shear_strength=1e-9 \
      --set preparation.adjust_friction=false --set loading.final_axial_strain=0.002
    expect_completed 0.002 && expect_finite ;;
  frictionless_unjammed_refused)
    run 1 --set contact.friction=0 --set contact.normal_strength=1e-9 \
      --set contact.shear_strength=1e-9
    expect_message "its bonds cannot hold it"
    expect_nothing_written ;;
  frictionless)
    run 0 --set contact.friction=0 --set contact.normal_strength=1e-9 \
      --set contact.shear_strength=1e-9 --set preparation.adjust_friction=false \
      --set preparation.compaction_friction=0 --set loading.final_axial_strain=5e-4
    expect_completed 5e-4 && expect_finite ;;
  softening_15_percent)
    # Completes, or stops cleanly after the peak; min_increment 1e-4 makes a stop come within
    # seconds (at the default 1e-6 it came at 1.6 % after 454 steps, 60–90 s).
    run any --set loading.final_axial_strain=0.15 --set solver.max_increment=5e-3 \
      --set solver.min_increment=1e-4
    case $? in
      0) expect_completed 0.15 ;;
      1) expect_stopped_with_checkpoint ;;
      *) fail "exit status neither 0 (completed) nor 1 (stopped)" ;;
    esac
    expect_finite ;;
  *) fail "unknown case" ;;
esac
echo "PASS $case"
