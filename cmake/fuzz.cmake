# libFuzzer targets over replan's input parsers (tests/fuzz/, docs/fuzzing.md). REPLAN_FUZZ=ON
# builds the whole project with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage instrumentation, and adds one fuzz target per input kind (target replan_fuzz builds
# them all) next to the tests. Clang only: the "asan" preset is this build (one sanitizer build
# for the tests and the fuzzers), or
#   CXX=clang++-14 cmake -S . -B build/fuzz -DREPLAN_FUZZ=ON
# Included after every library target is defined (the flags go on replan_warnings, which every
# library, the CLI, the tests and the fuzz targets link; target properties are read at
# generation time).
option(REPLAN_FUZZ "Build the libFuzzer targets (tests/fuzz/): clang, ASan + UBSan, whole project" OFF)
if(NOT REPLAN_FUZZ)
  return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "REPLAN_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID} "
                      "(${CMAKE_CXX_COMPILER}): configure a fresh build directory with "
                      "`CXX=clang++-14 cmake -S . -B build/fuzz -DREPLAN_FUZZ=ON` or "
                      "`cmake --preset asan` (apt-get install clang libfuzzer-14-dev; "
                      "scripts/install-deps.sh --clang does)")
endif()
# libFuzzer's runtime is its own Debian package (libfuzzer-14-dev), apart from clang's.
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
                      "libFuzzer (apt-get install libfuzzer-14-dev; scripts/install-deps.sh --clang does)")
endif()

# The whole project: every library, the CLI, the tests and the fuzz targets. -O1 with line tables
# whatever the build type (a third of the compile time of -O2 -g, and the sanitizers' reports
# still name file and line), and assert() on (-UNDEBUG): a failed assertion is a finding.
target_compile_options(replan_warnings INTERFACE
  -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link
  -fno-omit-frame-pointer -gline-tables-only -O1 -UNDEBUG)
target_link_options(replan_warnings INTERFACE -fsanitize=address,undefined)

# Warnings clang 14 gives where g++ 12 does not, for this build only (the g++ build keeps every
# warning). None so far: add targeted -Wno-... flags here, each with the reason.

# An instrumented Python module cannot be loaded into Debian's uninstrumented interpreter.
if(REPLAN_PYTHON_ENABLED)
  message(STATUS "REPLAN_FUZZ: the Python module is left out of the default build "
                 "(configure with -DREPLAN_WITH_PYTHON=OFF, as the asan preset does)")
  set_target_properties(replan_python replan_python_files PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()

add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/tests/fuzz)
