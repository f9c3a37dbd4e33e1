#!/bin/bash
# The explicit scheme's rate check on FBS02 (docs/explicit.md): the scene under solver.scheme
# explicit at inertial numbers I, I/2, I/4, ... (the increments' halving, for the rate), each
# run into OUT/I_<value>, then the halving table (jobs/rate_convergence_table.py): peak, strain at
# the peak, plateau, broken bonds, band angle against the bounds, the kinetic-energy ratio, the
# largest inertia ratio before the peak, and the cost. A run already in OUT is reused.
#   usage: jobs/rate-convergence.sh OUT [I ...] [-- --set key=value ...]   (default I: 1e-3
#          5e-4 2.5e-4; NP ranks, default 2)
source "$(dirname "$0")/common.sh"
out=${1:?usage: jobs/rate-convergence.sh OUT [I ...] [-- --set key=value ...]}
shift
numbers=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do numbers+=("$1"); shift; done
[ "${1:-}" != "--" ] || shift
[ ${#numbers[@]} -gt 0 ] || numbers=(1e-3 5e-4 2.5e-4)
require_csm
# The scene's implicit path (rupture passes, lateral control) has no meaning here.
explicit=(--set solver.scheme=explicit --set solver.max_rupture_passes=0
          --set path.control=platen)
columns=()
for I in "${numbers[@]}"; do
  dir=$out/I_$I
  if [ ! -e "$dir/curve.csv" ]; then
    record_run "$dir" mpi_launch "$CSM_BIN" run "$CSM_SCENES/fbs02-compression.yaml" --out "$dir" \
      "${explicit[@]}" --set loading.inertial_number="$I" "$@"
    echo "job: I = $I ended with exit status $RUN_STATUS"
  fi
  columns+=("$dir:I = $I")
done
/usr/bin/python3 "$(dirname "$0")/rate_convergence_table.py" "${columns[@]}"
# The last halving figure by figure, with the bands' diagonals (the increment check's tool).
if [ ${#numbers[@]} -ge 2 ]; then
  coarse=${numbers[${#numbers[@]}-2]} fine=${numbers[${#numbers[@]}-1]}
  "$CSM_TOOLS/increment_convergence" "$out/I_$coarse" "$out/I_$fine" \
    --names "I = $coarse" "I = $fine" --out "$out/post" || [ $? -eq 1 ]  # 1: a figure failed
  cat "$out/post/increment_convergence.md"
fi
