#!/usr/bin/env bash
# Builds the robot-model and collision tests (FK, CAPT, the arm checker and its SIMD kernels)
# for two x86-64 levels besides the build for this CPU, and runs them:
#   - x86-64-v3 (AVX2 + FMA, no AVX-512), one kernel of 8 lanes;
#   - a portable build at baseline x86-64 (SSE2), with every kernel (SSE2, AVX2, AVX-512)
#     compiled and chosen at run time: its tests run each kernel this CPU can run, and once
#     more with the SSE2 kernel forced.
# A level this CPU cannot run is built but not run (said so). Usage: test-isa-levels.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${1:-$(nproc)}"
common=(-DCMAKE_BUILD_TYPE=Release -DREPLAN_BUILD_BENCHMARKS=OFF -DREPLAN_WITH_OMPL=OFF -DREPLAN_WITH_VIEWER=OFF
        -DREPLAN_WITH_PYTHON=OFF)

cpu_has() {  # every flag named is in /proc/cpuinfo
  local f
  for f in "$@"; do grep -qw "$f" /proc/cpuinfo || return 1; done
}

build_and_test() {  # name, cmake options...
  local name="$1"
  shift
  echo "== $name: build"
  cmake -S . -B "build/$name" "${common[@]}" "$@" >/dev/null
  cmake --build "build/$name" --target replan_collision_tests -j "$jobs"
}

if [ "$(uname -m)" != "x86_64" ]; then
  echo "test-isa-levels: not an x86-64 machine; nothing to do"
  exit 0
fi

build_and_test isa-x86-64-v3 "-DCMAKE_CXX_FLAGS=-march=x86-64-v3"
if cpu_has avx2 fma bmi2 movbe; then
  echo "== isa-x86-64-v3: test"
  ctest --test-dir build/isa-x86-64-v3 -L collision -j "$jobs" --output-on-failure
else
  echo "== isa-x86-64-v3: this CPU has no AVX2 + FMA: built, not run"
fi

build_and_test portable-x86-64 -DREPLAN_PORTABLE=ON "-DCMAKE_CXX_FLAGS=-march=x86-64"
echo "== portable-x86-64: test (every kernel this CPU runs)"
ctest --test-dir build/portable-x86-64 -L collision -j "$jobs" --output-on-failure
echo "== portable-x86-64: test with REPLAN_SIMD=sse2"
REPLAN_SIMD=sse2 ctest --test-dir build/portable-x86-64 -L collision -j "$jobs" --output-on-failure
