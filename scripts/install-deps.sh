#!/usr/bin/env bash
# Installs exactly the Debian packages replan builds and tests with. Idempotent: when every
# package is already present it does nothing (no apt-get update, no network).
set -euo pipefail

packages=(
  build-essential        # g++ 12, make
  cmake                  # build system (>= 3.22 for presets)
  libgtest-dev           # unit tests
  libgmock-dev           # matchers in unit tests
  libbenchmark-dev       # microbenchmarks
  libtomlplusplus-dev    # world files (TOML)
  nlohmann-json3-dev     # trace and summary files (JSON)
  libboost-dev           # Boost.Geometry (the oracle's polygons); Boost.Math (statistics tests)
  libsqlite3-dev         # experiment results databases
  sqlite3                # the sqlite3 shell, to query results databases by hand
  python3-matplotlib     # experiment figures (scripts/figures.py, run with /usr/bin/python3)
  python3-dev            # the Python module (python/): headers of Debian's /usr/bin/python3
  pybind11-dev           # the Python module's bindings
  python3-numpy          # the Python module's arrays
  python3-pytest         # the Python module's tests
  python3-pandas         # results as DataFrames (replan.Results.runs_frame), tested
  libtinyxml2-dev        # robot models (URDF, SRDF)
  libyaml-cpp-dev        # MoveIt planning scenes (YAML)
  libeigen3-dev          # independent forward-kinematics reference in the arm tests
  libompl-dev            # optional OMPL bridge: OMPL 1.5.2's planners as ompl:<Name> (REPLAN_WITH_OMPL)
  clang-format           # the source format check (clang-format 14, .clang-format)
  chromium               # the arm-trace viewer's headless browser test (tests/viewer/viewer_headless_chromium.py)
)
# The arm-trace viewer (REPLAN_WITH_VIEWER) is bundled with npm at build time. A nodejs package
# that ships its own npm (NodeSource's) conflicts with Debian's npm: add npm only when missing.
if ! command -v node >/dev/null 2>&1; then packages+=(nodejs); fi
if ! command -v npm >/dev/null 2>&1; then packages+=(npm); fi

# --clang: also the sanitizer build's compiler and libFuzzer (the asan preset: make test-asan,
# make fuzz, docs/fuzzing.md); the other builds need neither.
if [ "${1:-}" = "--clang" ]; then
  packages+=(clang libfuzzer-14-dev)  # clang 14: libFuzzer, ASan + UBSan
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
