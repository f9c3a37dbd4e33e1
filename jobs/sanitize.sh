#!/bin/bash
# Every ctest test under AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer (CMake
# option CSM_SANITIZE=ON, configured as tools/sanitizers/options.sh says), in a build folder of
# its own: the nightly check of docs/contributing.md. Slow: run it niced.
#   usage: jobs/sanitize.sh [BUILD_DIR]       (default <repo>/build-sanitize; logs inside it)
#   TARGETS      the targets built (default: all)
#   CTEST_REGEX  the tests run (default: all); CTEST_EXCLUDE the tests left out (default: none)
#   PART         a name for that part of the suite: its log is sanitize-ctest-PART.log and its
#                reports go to reports-PART/ (default: sanitize-ctest.log, reports/)
#   JOBS         parallel compile and test jobs (default 2)
# The run-time options (halt on the first report, the suppressions of Open MPI's exit-time
# allocations) are tools/sanitizers/options.sh's; the ranks of the MPI tests get them too.
source "$(dirname "$0")/common.sh"
source "$CSM_TOP/tools/sanitizers/options.sh"
build=${1:-$CSM_TOP/build-sanitize}
# Each report goes to a file of its own, reports[-PART]/KIND.PID, rather than to the stderr
# of a process whose output a test may have captured; the summary at the end lists them.
reports=$build/reports${PART:+-$PART}
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS=$ASAN_OPTIONS:log_path=$reports/asan
export UBSAN_OPTIONS=$UBSAN_OPTIONS:log_path=$reports/ubsan
log=$build/sanitize-ctest${PART:+-$PART}.log
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
start=$SECONDS
nice cmake -S "$CSM_TOP" -B "$build" "${sanitize_configure[@]}" "${launcher[@]}" \
  > "$build/sanitize-configure.log"
targets=()
for target in ${TARGETS:-all}; do targets+=(--target "$target"); done
nice cmake --build "$build" -j"${JOBS:-2}" "${targets[@]}" > "$build/sanitize-build.log"
built=$SECONDS
status=0
exclude=()
[ -z "${CTEST_EXCLUDE:-}" ] || exclude=(-E "$CTEST_EXCLUDE")
nice ctest --test-dir "$build" -j"${JOBS:-2}" -R "${CTEST_REGEX:-.}" "${exclude[@]}" \
  --output-on-failure > "$log" 2>&1 || status=$?
tail -n 15 "$log"
# A report fails its test; the first lines of each say what and where.
for report in "$reports"/*; do
  [ -e "$report" ] || continue
  echo "== $report"
  grep -m 1 -E 'ERROR: |runtime error:' "$report" || true
  grep -m 3 -E '^ +#[0-9]+ .* in ' "$report" || true
done
echo "sanitize: build $((built - start)) s, tests $((SECONDS - built)) s, ctest exit $status" \
     "(logs in $build)"
exit "$status"
