#!/bin/bash
# csm set-up: install what is missing from Debian's packages, configure, build, then
#   demo  the paper's FBS02 compression on two ranks and its report (jobs/demo.sh): the last
#         line printed is the path of report.html; exit 1 when the run stopped early
#   test  check the style of the changed lines (tools/check-style), run the whole test suite
#         under ctest, then the sanitized subset (tools/sanitizers/ci-subset.sh, in its own
#         folder BUILD-sanitize-ci or CSM_SANITIZE_CI_DIR), failing if any fails (CI runs
#         this; it also installs chromium, for the test that opens a report in a headless
#         browser, which skips without it)
#   build only build
# Every mode also makes `import csm` work for Debian's python3 (tools/install-python-path).
# Idempotent; nothing is downloaded except by the package manager.
set -euo pipefail
mode=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
build=${CSM_BUILD_DIR:-$top/build}

packages=(g++ cmake make pkg-config git openmpi-bin libopenmpi-dev libpetsc-real-dev
  libhdf5-openmpi-dev libeigen3-dev libmetis-dev libboost-serialization-dev libyaml-cpp-dev
  libcli11-dev libsuitesparse-dev libgtest-dev libgmock-dev libbenchmark-dev python3-numpy
  python3-matplotlib python3-h5py python3-yaml clang-format clang-tidy pybind11-dev
  python3-pybind11 python3-dev)
# The tests' extras: an HTML5 parser, pytest (the Python module's tests), GNU time (the peak
# memory of each hostile input, tests/faults/hostile_run.py), and the headless
# browser that opens a report (its test skips, saying so, where chromium cannot be installed).
test_packages=(python3-html5lib python3-pytest time)
browser_packages=(chromium chromium-driver)

updated=no
# install_missing PACKAGE...: installs those not installed yet; returns apt-get's status.
install_missing() {
  local missing=() p sudo_cmd=""
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  echo "csm setup: installing ${missing[*]}"
  [ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
  [ "$updated" = yes ] || { $sudo_cmd apt-get update -qq; updated=yes; }
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
}

install_missing "${packages[@]}"
if [ "$mode" = test ]; then
  install_missing "${test_packages[@]}"
  install_missing "${browser_packages[@]}" ||
    echo "csm setup: could not install ${browser_packages[*]}: the browser test of the report will skip" >&2
fi

cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"

bash "$top/tools/install-python-path" "$build"

case "$mode" in
  build) ;;
  demo)
    CSM_BUILD_DIR=$build exec bash "$top/jobs/demo.sh" "${CSM_DEMO_OUT:-$top/out/demo-$(date +%Y%m%d-%H%M%S)}" ;;
  test)
    style=0
    CSM_BUILD_DIR=$build bash "$top/tools/check-style" || style=$?
    ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
    bash "$top/tools/sanitizers/ci-subset.sh" "${CSM_SANITIZE_CI_DIR:-$build-sanitize-ci}"
    if ((style)); then echo "csm setup: tools/check-style failed (above)" >&2; exit "$style"; fi ;;
  *) echo "usage: tools/setup.sh [build|demo|test]" >&2; exit 2 ;;
esac
