#!/bin/bash
# The unit and MPI tests under AddressSanitizer and UndefinedBehaviorSanitizer (CMake option
# CSM_SANITIZE=ON), in a build folder of their own. Slow: run it niced, on an idle machine.
#   usage: jobs/sanitize.sh [BUILD_DIR]       (default <repo>/build-sanitize; logs inside it)
#   TARGETS  the targets built (default: all); CTEST_REGEX the tests run (default: all but the
#            fault campaign, whose timed kills mean little under the sanitizers' slowdown)
#   JOBS     parallel compile jobs (default 2)
# Open MPI's own allocations at exit are not csm's leaks: LeakSanitizer is off; any ASan or
# UBSan report fails the test that triggered it (halt_on_error).
source "$(dirname "$0")/common.sh"
build=${1:-$CSM_TOP/build-sanitize}
export ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
start=$SECONDS
mkdir -p "$build"
nice cmake -S "$CSM_TOP" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCSM_SANITIZE=ON -DCSM_BUILD_BENCH=OFF \
  > "$build/sanitize-configure.log"
targets=()
for target in ${TARGETS:-all}; do targets+=(--target "$target"); done
nice cmake --build "$build" -j"${JOBS:-2}" "${targets[@]}" > "$build/sanitize-build.log"
built=$SECONDS
status=0
nice ctest --test-dir "$build" -j"${JOBS:-2}" -R "${CTEST_REGEX:-.}" -E 'faults.kill_campaign' \
  --output-on-failure --timeout 1800 > "$build/sanitize-ctest.log" 2>&1 || status=$?
tail -n 15 "$build/sanitize-ctest.log"
echo "sanitize: build $((built - start)) s, tests $((SECONDS - built)) s, ctest exit $status" \
     "(logs in $build)"
exit "$status"
