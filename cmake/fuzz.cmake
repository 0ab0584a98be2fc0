# libFuzzer targets over replan's input parsers (tests/fuzz/, docs/fuzzing.md). REPLAN_FUZZ=ON
# builds the whole project with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage instrumentation, and adds one fuzz target per input kind (target replan_fuzz builds
# them all). Clang only: configure a fresh build directory with the "fuzz" preset, or
#   CXX=clang++-14 cmake -S . -B build/fuzz -DREPLAN_FUZZ=ON
# Included after every library target is defined (the flags go on replan_warnings, which every
# library, the CLI and the fuzz targets link; target properties are read at generation time).
option(REPLAN_FUZZ "Build the libFuzzer targets (tests/fuzz/): clang, ASan + UBSan, whole project" OFF)
if(NOT REPLAN_FUZZ)
  return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "REPLAN_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID} "
                      "(${CMAKE_CXX_COMPILER}): configure a fresh build directory with "
                      "`CXX=clang++-14 cmake -S . -B build/fuzz -DREPLAN_FUZZ=ON` or "
                      "`cmake --preset fuzz` (apt-get install clang libfuzzer-14-dev; "
                      "scripts/install-deps.sh does)")
endif()# libFuzzer's runtime is its own Debian package (libfuzzer-14-dev), apart from clang's.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer,address,undefined)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer,address,undefined)
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] REPLAN_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT REPLAN_HAVE_LIBFUZZER)
  message(FATAL_ERROR "REPLAN_FUZZ=ON: ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer: install "
                      "libFuzzer (apt-get install libfuzzer-14-dev; scripts/install-deps.sh does)")
endif()

# The whole project: every library, the CLI and the fuzz targets. -O1 -g whatever the build
# type (the fuzz preset says Debug), and assert() on (-UNDEBUG): a failed assertion is a finding.
target_compile_options(replan_warnings INTERFACE
  -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link
  -fno-omit-frame-pointer -g -O1 -UNDEBUG)
target_link_options(replan_warnings INTERFACE -fsanitize=address,undefined)

# Warnings clang 14 gives where g++ 12 does not, for this build only (the g++ build keeps every
# warning). None so far: add targeted -Wno-... flags here, each with the reason.

# The fuzz build holds the fuzz targets: the tests and benchmarks would only be slow copies of
# the asan preset's (REPLAN_BUILD_TESTS and REPLAN_BUILD_BENCHMARKS are read after this file).
if(REPLAN_BUILD_TESTS OR REPLAN_BUILD_BENCHMARKS)
  message(STATUS "REPLAN_FUZZ: building without the tests and benchmarks (the asan preset has them)")
  set(REPLAN_BUILD_TESTS OFF)
  set(REPLAN_BUILD_BENCHMARKS OFF)
endif()
# An instrumented Python module cannot be loaded into Debian's uninstrumented interpreter.
if(REPLAN_PYTHON_ENABLED)
  message(STATUS "REPLAN_FUZZ: the Python module is left out of the default build "
                 "(configure with -DREPLAN_WITH_PYTHON=OFF, as the fuzz preset does)")
  set_target_properties(replan_python replan_python_files PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()

add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/tests/fuzz)
