#!/bin/bash
# The sanitized subset sized for CI (not yet a step of tools/setup.sh test: docs/contributing.md):
# the micro unit tests and one MPI smoke run (the smoke scene through csm on 2 ranks) under
# AddressSanitizer, LeakSanitizer and UBSan, halting on the first report. A build folder of its
# own with only the two targets they need (csm_micro_tests, csm); jobs/sanitize.sh runs the rest.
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
cmake --build "$build" -j "$(nproc)" --target csm_micro_tests csm > "$build/ci-subset-build.log" ||
  { tail -n 30 "$build/ci-subset-build.log"; exit 1; }
built=$SECONDS
ctest --test-dir "$build" -L '^micro$' -j "$(nproc)" --output-on-failure
ctest --test-dir "$build" -R '^run\.smoke_np2(_clean)?$' --output-on-failure
echo "csm setup: sanitized subset passed (build $((built - start)) s, tests $((SECONDS - built)) s)"
