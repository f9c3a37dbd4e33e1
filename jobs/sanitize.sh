#!/bin/bash
# The unit and MPI tests under AddressSanitizer and UndefinedBehaviorSanitizer (CMake option
# CSM_SANITIZE=ON), in a build folder of their own. Slow: run it niced, on an idle machine.
#   usage: jobs/sanitize.sh [BUILD_DIR] [CTEST_REGEX]
#   BUILD_DIR default <repo>/build-sanitize; CTEST_REGEX default: every test but the long
#   whole-run campaigns (the gtest suites, the comm MPI runs, the run and fault tests).
# Open MPI's own allocations at exit are not csm's leaks: LeakSanitizer is off; any ASan or
# UBSan report fails the test that triggered it (halt_on_error).
source "$(dirname "$0")/common.sh"
build=${1:-$CSM_TOP/build-sanitize}
regex=${2:-.}
export ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
start=$SECONDS
nice cmake -S "$CSM_TOP" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCSM_SANITIZE=ON -DCSM_BUILD_BENCH=OFF \
  > "$build.configure.log"
nice cmake --build "$build" -j"${JOBS:-2}" > "$build.build.log"
built=$SECONDS
status=0
nice ctest --test-dir "$build" -j"${JOBS:-2}" -R "$regex" -E 'faults.kill_campaign' --output-on-failure \
  --timeout 1800 > "$build.ctest.log" 2>&1 || status=$?
tail -n 15 "$build.ctest.log"
echo "sanitize: build $((built - start)) s, tests $((SECONDS - built)) s, ctest exit $status (log $build.ctest.log)"
exit "$status"
