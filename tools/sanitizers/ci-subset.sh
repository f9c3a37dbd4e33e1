#!/bin/bash
# The sanitized subset CI runs (the last step of tools/setup.sh test; docs/contributing.md): the
# micro unit tests and an MPI run of the farm on 2 ranks under AddressSanitizer, LeakSanitizer
# and UBSan, halting on the first report. The MPI run is the farm driver's (tests/comm: trial
# evaluations, rollbacks, migrations between the ranks, checked bit for bit against 1 rank),
# which needs only csm_comm; the csm executable's runs, the smoke scene among them, are the
# nightly's (jobs/sanitize.sh), for CI's time. A build folder of its own with the two targets.
#   usage: tools/sanitizers/ci-subset.sh [BUILD_DIR]   (default <repo>/build-sanitize-ci)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$top/build-sanitize-ci}
source "$top/tools/sanitizers/options.sh"
start=$SECONDS
# UBSan's alignment and null checks left out: a fifth of the compile time (measured), x86 does
# not trap on misaligned loads, and ASan reports a null dereference as a SEGV with its stack.
cmake -S "$top" -B "$build" "${sanitize_configure[@]}" -DCSM_SANITIZE_SKIP=alignment,null \
  -DCSM_BUILD_PYTHON=OFF > /dev/null
cmake --build "$build" -j "$(nproc)" --target csm_micro_tests comm_farm_driver \
  > "$build/ci-subset-build.log" || { tail -n 30 "$build/ci-subset-build.log"; exit 1; }
built=$SECONDS
ctest --test-dir "$build" -L '^micro$' -j "$(nproc)" --output-on-failure
ctest --test-dir "$build" -R '^comm_(clean_runs|np1|np2_rotate|same_np1_np2_rotate)$' \
  --output-on-failure
echo "csm setup: sanitized subset passed (build $((built - start)) s, tests $((SECONDS - built)) s)"
