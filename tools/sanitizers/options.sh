# The sanitizers' run-time options for a build configured with -DCSM_SANITIZE=ON (sourced, not
# run, by jobs/sanitize.sh and tools/setup.sh test; source it before running such a build's
# tests by hand). mpirun passes them on to every rank.
# - Halt on the first report, ASan's and UBSan's alike, with SIGABRT: a test that expects csm
#   to exit 1 or 2 cannot pass on a report (ASan's own exit status would be 1).
# - LeakSanitizer on, Open MPI's exit-time allocations suppressed by lsan.supp (only third-party
#   libraries there). Its rules need the whole allocation stack, unwound through libraries
#   built without frame pointers: fast_unwind_on_malloc=0.
# - The Python module's tests preload the runtimes into /usr/bin/python3 and turn LSan off there
#   (tests/python/CMakeLists.txt says why).
sanitizer_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1:fast_unwind_on_malloc=0:check_initialization_order=1:strict_init_order=1
export LSAN_OPTIONS=suppressions=$sanitizer_dir/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
unset sanitizer_dir
# How a sanitized build folder is configured: -O1 with line tables only (-g1), which compiles in
# less than half the time of RelWithDebInfo's -O2 -g, and the reports still name file and line.
# Bash array for the sourcing script: cmake -S . -B DIR "${sanitize_configure[@]}".
sanitize_configure=(-DCSM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DCSM_BUILD_BENCH=OFF)
