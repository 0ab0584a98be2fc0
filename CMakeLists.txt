cmake_minimum_required(VERSION 3.22)
project(replan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REPLAN_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(REPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# A portable build: baseline code for the target architecture, and on x86-64 the arm's SIMD
# kernels once per level (SSE2, AVX2, AVX-512), chosen at run time (collision/simd_kernels.hpp).
option(REPLAN_PORTABLE "Baseline code; the arm's SIMD kernels chosen at run time" OFF)
# OMPL bridge (src/replan/ompl/): AUTO = when Debian's libompl-dev is installed; ON = required.
set(REPLAN_WITH_OMPL AUTO CACHE STRING "OMPL planners as ompl:<Name> (AUTO, ON or OFF)")
set_property(CACHE REPLAN_WITH_OMPL PROPERTY STRINGS AUTO ON OFF)

# Dependencies: Debian packages only (scripts/install-deps.sh installs them).
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost REQUIRED)  # header-only Boost.Geometry (the oracle's polygon operations)
find_package(SQLite3 REQUIRED)   # experiment results databases (libsqlite3-dev)
find_package(Threads REQUIRED)   # experiment run --jobs N
find_package(tinyxml2 REQUIRED)   # URDF and SRDF robot models
find_package(yaml-cpp REQUIRED)   # MoveIt planning-scene YAML
include(cmake/ompl.cmake)         # sets REPLAN_OMPL_ENABLED and the target replan_ompl_deps

# Version recorded with every result: project version plus the git commit, when known.
set(REPLAN_VERSION_STRING "${PROJECT_VERSION}")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE REPLAN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET RESULT_VARIABLE git_result)
  if(git_result EQUAL 0 AND REPLAN_GIT_COMMIT)
    set(REPLAN_VERSION_STRING "${PROJECT_VERSION}+${REPLAN_GIT_COMMIT}")
  endif()
endif()

add_library(replan_warnings INTERFACE)
target_compile_options(replan_warnings INTERFACE -Wall -Wextra -Werror)
# g++ 12 reports -Wrestrict falsely inside libstdc++ for `"text" + std::string` at -O2 and
# above (GCC bug 105651, fixed in g++ 13); it flags no code of ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(replan_warnings INTERFACE -Wno-restrict)
endif()
# The SIMD code passes vectors wider than the target's registers by value, which gcc and clang note as
# an ABI difference (-Wpsabi). None crosses an instruction-set boundary: it all lives in
# per-instruction-set namespaces (robots/simd.hpp), so the note never applies.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(replan_warnings INTERFACE -Wno-psabi)
endif()
if(REPLAN_SANITIZE)
  target_compile_options(replan_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(replan_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(REPLAN_PORTABLE AND CMAKE_CXX_FLAGS MATCHES "-march=native")
  message(FATAL_ERROR "REPLAN_PORTABLE=ON builds baseline code: remove -march=native from "
                      "CMAKE_CXX_FLAGS ('${CMAKE_CXX_FLAGS}'); use the 'portable' preset")
endif()

# Position-independent code everywhere: the Python module (a shared object) links the same
# static libraries, and so may a user's own shared library.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(cmake/replan_library.cmake)
# The libraries, one per concept, each depending only on those before it (docs/architecture.md):
#   planning (header-only) <- collision <- arm <- viewer
#   planning <- simulation <- [ompl] <- catalog <- experiments, benchmarks <- the CLI
replan_library(planning HEADER_ONLY FOLDERS core geometry spaces planners)
replan_library(collision FOLDERS robots collision PUBLIC replan_planning
               PRIVATE tinyxml2::tinyxml2 yaml-cpp)
replan_library(simulation FOLDERS environments incremental oracle
               PUBLIC replan_planning nlohmann_json::nlohmann_json
               PRIVATE tomlplusplus::tomlplusplus Boost::headers)
if(REPLAN_OMPL_ENABLED)
  replan_library(ompl FOLDERS ompl PUBLIC replan_simulation
                 PRIVATE $<BUILD_INTERFACE:replan_ompl_deps> $<LINK_ONLY:${REPLAN_OMPL_LIBRARY}>)
  set(REPLAN_OMPL_TARGET replan_ompl)
endif()
replan_library(catalog FOLDERS catalog PUBLIC replan_simulation ${REPLAN_OMPL_TARGET})
replan_library(arm FOLDERS arm PUBLIC replan_collision PRIVATE yaml-cpp)
replan_library(viewer FOLDERS viewer PUBLIC replan_arm replan_simulation nlohmann_json::nlohmann_json)
replan_library(experiments FOLDERS experiments
               PUBLIC replan_catalog replan_arm replan_viewer nlohmann_json::nlohmann_json
               PRIVATE tomlplusplus::tomlplusplus SQLite::SQLite3 Threads::Threads)
replan_library(benchmarks FOLDERS benchmarks PUBLIC replan_catalog replan_arm PRIVATE yaml-cpp)
if(REPLAN_OMPL_ENABLED)
  target_compile_definitions(replan_catalog PUBLIC REPLAN_WITH_OMPL=1)
endif()
# replan::replan: all of the above, for programs that use the whole toolkit.
add_library(replan INTERFACE)
add_library(replan::replan ALIAS replan)
target_link_libraries(replan INTERFACE replan_experiments replan_benchmarks)
set_property(GLOBAL APPEND PROPERTY REPLAN_LIBRARY_TARGETS replan)

# What every user of the SIMD headers needs: the -Wpsabi note explained above, for their code too.
target_compile_options(replan_collision INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-psabi>)
set(REPLAN_KERNEL_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/replan/collision/arm_kernels.cpp)
if(REPLAN_PORTABLE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  # The kernel source once per x86-64 level; its #pragma GCC target region raises the level.
  get_target_property(_collision_sources replan_collision SOURCES)
  list(REMOVE_ITEM _collision_sources ${REPLAN_KERNEL_SOURCE})
  set_property(TARGET replan_collision PROPERTY SOURCES ${_collision_sources})
  foreach(level IN ITEMS 1 3 4)
    add_library(replan_kernels_${level} OBJECT ${REPLAN_KERNEL_SOURCE})
    target_compile_definitions(replan_kernels_${level} PRIVATE REPLAN_KERNEL_LEVEL=${level})
    target_include_directories(replan_kernels_${level} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_features(replan_kernels_${level} PRIVATE cxx_std_20)
    target_link_libraries(replan_kernels_${level} PRIVATE replan_warnings)
    target_sources(replan_collision PRIVATE $<TARGET_OBJECTS:replan_kernels_${level}>)
  endforeach()
  set_source_files_properties(src/replan/collision/simd_kernels.cpp PROPERTIES
    COMPILE_DEFINITIONS REPLAN_PORTABLE_KERNELS=1)
  set(REPLAN_BUILD_KIND "portable")
else()
  set(REPLAN_BUILD_KIND "native")
endif()
message(STATUS "replan: ${REPLAN_BUILD_KIND} build (REPLAN_PORTABLE=${REPLAN_PORTABLE})")

set_source_files_properties(src/replan/incremental/records_json.cpp PROPERTIES
  COMPILE_DEFINITIONS "REPLAN_VERSION=\"${REPLAN_VERSION_STRING}\"")
# The FR3 model is compiled in (robots/fr3_model.hpp), so `replan arm` needs no files.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/robots/fr3/fr3.urdf REPLAN_FR3_URDF)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/robots/fr3/fr3.srdf REPLAN_FR3_SRDF)
configure_file(cmake/fr3_model_data.inc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/fr3_model_data.inc @ONLY)
target_include_directories(replan_collision PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
include(cmake/viewer.cmake)          # the arm-trace viewer page (REPLAN_WITH_VIEWER)
include(cmake/python.cmake)          # the Python module `replan` (REPLAN_WITH_PYTHON)
include(cmake/fuzz.cmake)            # libFuzzer targets over the input parsers (REPLAN_FUZZ)

file(GLOB REPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/replan/cli/*.cpp)
add_executable(replan_cli ${REPLAN_CLI_SOURCES})
set_target_properties(replan_cli PROPERTIES OUTPUT_NAME replan)
target_link_libraries(replan_cli PRIVATE replan::replan replan_warnings)

# Installation: the libraries, their public headers, the CLI and a CMake package, so that
# another project can find_package(replan) and link replan::planning, replan::arm, ... (examples/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
get_property(REPLAN_LIBRARY_TARGETS GLOBAL PROPERTY REPLAN_LIBRARY_TARGETS)
install(TARGETS ${REPLAN_LIBRARY_TARGETS} EXPORT replanTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS replan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES scripts/figures.py DESTINATION ${CMAKE_INSTALL_DATADIR}/replan)
# Where `replan experiment report` finds figures.py: installed, relative to the installed CLI
# (so that the prefix may move), else in this source tree.
file(RELATIVE_PATH REPLAN_FIGURES_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/replan/figures.py)
target_compile_definitions(replan_cli PRIVATE REPLAN_FIGURES_FROM_BINDIR="${REPLAN_FIGURES_FROM_BINDIR}"
                           REPLAN_FIGURES_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/scripts/figures.py")
# The public headers of each library's folders; internal/ headers stay in the source tree.
get_property(REPLAN_LIBRARY_FOLDERS GLOBAL PROPERTY REPLAN_LIBRARY_FOLDERS)
foreach(folder IN LISTS REPLAN_LIBRARY_FOLDERS)
  install(DIRECTORY src/replan/${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/replan
          FILES_MATCHING PATTERN "*.hpp" PATTERN "internal" EXCLUDE)
endforeach()
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/replan/robots)  # the FR3 model
install(EXPORT replanTargets NAMESPACE replan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/replan)
configure_package_config_file(cmake/replanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/replanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/replan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/replanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/replanConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/replanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/replan)

if(REPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
