#!/bin/bash
# Side by side with LAMMPS and YADE, in one go, one program at a time (never two at once):
#   1. DEM kernel, one core each: csm's Gear step (csm_peer_dem) and LAMMPS gran/hooke/history
#      (gran2d-ve400.in) on the same 400-disk periodic packing, same constants and loading;
#   2. whole FEM×DEM biaxial test on two processes: YADE's FEMxDEM biaxialSmooth.py
#      (../shared/peers/peer-yade.sh) and csm run on config/scenes/yade-biaxial.yaml, the
#      same mesh, grains per VE and load steps.
# Then prints the tables of the peer comparisons (docs/PERFORMANCE.md, P7).
#
# Usage: bench/peers/run_peers.sh BUILD_DIR OUT_DIR [LOAD_STEPS]
#   BUILD_DIR  a Release build of csm (holds bench/peers/csm_peer_dem and comm/app/csm)
#   OUT_DIR    created; must not exist (nothing is overwritten)
#   LOAD_STEPS load steps of 1e-3 for both FEM×DEM runs (default 3; YADE takes ~80 s each)
# Environment: DEM_STEPS (default 50000) and REPEATS (default 3) of the kernel runs;
#   PEER_YADE (default ../shared/peers/peer-yade.sh, relative to the repository's top).
set -euo pipefail

fail() { echo "run_peers.sh: $*" >&2; exit 2; }

[ $# -ge 2 ] && [ $# -le 3 ] || fail "usage: run_peers.sh BUILD_DIR OUT_DIR [LOAD_STEPS]"
build=$(realpath "$1")
out=$2
load_steps=${3:-3}
dem_steps=${DEM_STEPS:-50000}
repeats=${REPEATS:-3}
here=$(dirname "$(realpath "$0")")
repo=$(realpath "$here/../..")
peer_yade=${PEER_YADE:-$repo/../shared/peers/peer-yade.sh}
python=/usr/bin/python3

command -v lmp > /dev/null || fail "lmp (LAMMPS) not found: apt-get install -y lammps"
command -v yade > /dev/null || fail "yade not found: apt-get install -y yade"
[ -d /usr/lib/python3-escript ] || fail "python3-escript not found: apt-get install -y python3-escript"
[ -r "$peer_yade" ] || fail "$peer_yade (the YADE driver) not found; set PEER_YADE"
[ -x "$python" ] || fail "$python not found"
for exe in bench/peers/csm_peer_dem comm/app/csm; do
  [ -x "$build/$exe" ] || fail "$build/$exe not found: cmake --build $build --target $(basename $exe)"
done
[[ "$load_steps" =~ ^[1-9][0-9]*$ ]] || fail "LOAD_STEPS must be a positive integer, got '$load_steps'"
[ -e "$out" ] && fail "$out exists; give a new OUT_DIR"
mkdir -p "$out"
out=$(realpath "$out")
export OMP_NUM_THREADS=1

note_load() { echo "$1 $(date -Is) $(uptime)" >> "$out/load.txt"; }
timed() {  # timed NAME COMMAND...: wall and CPU of the whole process tree to NAME.time
  local name=$1; shift
  "$python" "$here/tree_cpu.py" "$out/$name.time" -- "$@"
}

lscpu | head -20 > "$out/lscpu.txt"

# Rounds of one csm run and one LAMMPS run, so that both see the same spells of a shared
# machine's speed; the fastest of each is reported. csm writes the LAMMPS input in every round
# (the same packing each time); LAMMPS reads the first round's.
echo "== DEM kernel: $repeats rounds of csm then LAMMPS ($dem_steps steps each, fastest of each)"
mkdir -p "$out/dem/lammps"
for r in $(seq "$repeats"); do
  note_load "csm_kernel_$r"
  "$build/bench/peers/csm_peer_dem" --out "$out/dem/round.$r" --steps "$dem_steps" --repeats 1
  [ "$r" -gt 1 ] || cp "$out/dem/round.1/ve400.data" "$out/dem/round.1/params.in" \
    "$here/gran2d-ve400.in" "$out/dem/lammps/"
  note_load "lammps_kernel_$r"
  (cd "$out/dem/lammps" && lmp -in gran2d-ve400.in -log "log.$r.lammps" -screen none) ||
    fail "lmp failed, see $out/dem/lammps/log.$r.lammps"
done

echo "== FEM×DEM: YADE, then csm ($load_steps load steps, 2 processes each)"
# YADE's RVE is prepared first, untimed (peer-yade.sh skips that when 0.yade.gz exists), as
# csm's VE is prepared before its timed run.
mkdir -p "$out/yade"
(cd "$out/yade" && yade -n -x /usr/share/doc/yade/examples/FEMxDEM/prepareRVE.py \
  > prep.log 2>&1 < /dev/null) || fail "YADE's prepareRVE.py failed, see $out/yade/prep.log"
note_load yade_rve_cost
(cd "$out/yade" && yade -n -x "$here/yade_rve_cost.py" < /dev/null 2>&1 | grep "^yade_rve_cost") \
  > "$out/yade_rve_cost.txt" || fail "yade_rve_cost.py failed"
note_load yade_whole
timed yade bash "$peer_yade" "$out/yade" "$load_steps" | tee "$out/yade.txt"
grep -aq "Convergence reached" "$out/yade/bx.log" || fail "YADE did not converge a step; see $out/yade/bx.log"
note_load csm_whole
scene=$repo/config/scenes/yade-biaxial.yaml
# The VE is prepared with tight equilibrium tests (YADE's RVE is relaxed to 1e-3 unbalanced
# force); the run's own dem tests are loose on purpose (no hold after the ramp, as YADE).
"$build/comm/app/csm" prepare "$scene" --out "$out/yade-biaxial-ve.h5" \
  --set dem.hold_window=10 --set dem.stress_tolerance=1e-4 --set dem.force_tolerance=1e-3
final=$("$python" -c "print($load_steps * 1e-3)")
# -macro_snes_view: PETSc reports each solve's function evaluations, i.e. the rounds of VE
# evaluations (a Jacobian at the last F is answered from the trial, without DEM steps).
PETSC_OPTIONS="-macro_snes_view" timed csm mpirun --allow-run-as-root --oversubscribe -np 2 \
  "$build/comm/app/csm" run "$scene" --out "$out/csm" \
  --set "preparation.cache=$out/yade-biaxial-ve.h5" --set "loading.final_axial_strain=$final" \
  | tee "$out/csm.txt" | grep -v -e "^ " -e "^SNES Object"
note_load done

"$python" "$here/peer_table.py" "$out" | tee "$out/table.md"
