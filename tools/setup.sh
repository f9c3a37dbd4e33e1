#!/bin/bash
# csm set-up: install what is missing from Debian's packages, configure, build, then
#   demo  run the default scene (config/scenes/smoke.yaml) on two ranks
#   test  check the style of the changed lines (tools/check-style), then run the whole test
#         suite under ctest; fails if either fails
#   build only build
# Idempotent; nothing is downloaded except by the package manager.
set -euo pipefail
mode=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
build=${CSM_BUILD_DIR:-$top/build}

packages=(g++ cmake make pkg-config git openmpi-bin libopenmpi-dev libpetsc-real-dev
  libhdf5-openmpi-dev libeigen3-dev libmetis-dev libboost-serialization-dev libyaml-cpp-dev
  libcli11-dev libsuitesparse-dev libgtest-dev libgmock-dev libbenchmark-dev python3-numpy python3-matplotlib python3-h5py
  clang-format clang-tidy)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "csm setup: installing ${missing[*]}"
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"

mpi=(mpirun --oversubscribe -np 2)
[ "$(id -u)" -ne 0 ] || mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)

case "$mode" in
  build) ;;
  demo)
    out=${CSM_DEMO_OUT:-$top/out/smoke-$(date +%Y%m%d-%H%M%S)}
    "${mpi[@]}" "$build/comm/app/csm" run "$top/config/scenes/smoke.yaml" --out "$out"
    echo "csm setup: results in $out" ;;
  test)
    style=0
    CSM_BUILD_DIR=$build bash "$top/tools/check-style" || style=$?
    ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
    if ((style)); then echo "csm setup: tools/check-style failed (above)" >&2; exit "$style"; fi ;;
  *) echo "usage: tools/setup.sh [build|demo|test]" >&2; exit 2 ;;
esac
