find_package(GTest REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)  # the arm tests' independent FK reference
include(GoogleTest)

# The suites mirror src/replan/: tests/<folder>/*_test.cpp tests src/replan/<folder>/; shared
# helpers (independent reference checkers, CLI runners, CMake test scripts) are in support/.
file(GLOB_RECURSE REPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The robot-model and collision tests (FK, CAPT, the checker and its SIMD kernels) link only
# replan::collision: the builds for each x86-64 level (.ci/run) build just these.
file(GLOB REPLAN_COLLISION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robots/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/collision/*_test.cpp)
# Robot tests that read MotionBenchMaker requests (robots/mbm_*_test.cpp) need the benchmarks.
list(FILTER REPLAN_COLLISION_TEST_SOURCES EXCLUDE REGEX "/robots/mbm_[^/]*_test\\.cpp$")
list(REMOVE_ITEM REPLAN_TEST_SOURCES ${REPLAN_COLLISION_TEST_SOURCES})
add_executable(replan_collision_tests ${REPLAN_COLLISION_TEST_SOURCES})
target_include_directories(replan_collision_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(replan_collision_tests PRIVATE replan::collision replan_warnings GTest::gtest GTest::gmock
                      GTest::gtest_main Eigen3::Eigen tinyxml2::tinyxml2)
target_compile_definitions(replan_collision_tests PRIVATE REPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(replan_collision_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit-collision)

add_executable(replan_tests ${REPLAN_TEST_SOURCES})
target_include_directories(replan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(replan_tests PRIVATE replan::replan replan_warnings GTest::gtest GTest::gmock
                      GTest::gtest_main)
target_link_libraries(replan_tests PRIVATE Eigen3::Eigen tinyxml2::tinyxml2)  # the arm tests' references
target_compile_definitions(replan_tests PRIVATE
  REPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REPLAN_CLI="$<TARGET_FILE:replan_cli>")
add_dependencies(replan_tests replan_cli)
gtest_discover_tests(replan_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.cmake)
if(REPLAN_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_tests.cmake)
endif()

# The installed package works for another project: install into a scratch prefix, build
# examples/ against it with find_package(replan), run the example; the installed CLI uses the
# installed figure script. (Not under sanitizers: the example is built without them.)
if(NOT REPLAN_SANITIZE)
  add_test(NAME install.consumer_builds_and_runs
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
                   -DEXPERIMENT=${CMAKE_CURRENT_SOURCE_DIR}/data/experiment_tiny.toml
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                   "-DPYTHON=$<$<BOOL:${REPLAN_PYTHON_ENABLED}>:${Python_EXECUTABLE}>"
                   -DPYTHON_SITE=${REPLAN_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/install_consumer.cmake)
endif()

# The experiment commands end to end; figures only where Debian's matplotlib is installed.
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE no_matplotlib
                OUTPUT_QUIET ERROR_QUIET)
if(no_matplotlib EQUAL 0)
  set(REPLAN_TEST_FIGURES ON)
else()
  set(REPLAN_TEST_FIGURES OFF)
  message(STATUS "python3-matplotlib missing: the experiment pipeline test skips figures")
endif()
add_test(NAME experiment_cli.pipeline
         COMMAND ${CMAKE_COMMAND} -DREPLAN=$<TARGET_FILE:replan_cli>
                 -DEXPERIMENT=${CMAKE_CURRENT_SOURCE_DIR}/data/experiment_tiny.toml
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/experiment_pipeline
                 -DFIGURES=${REPLAN_TEST_FIGURES}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/experiments/experiment_pipeline.cmake)

# A build without OMPL or the viewer says so when asked for them (the asan preset is that build,
# so CI proves the project builds and passes its tests without both).
if(NOT REPLAN_OMPL_ENABLED)
  add_test(NAME cli.without_ompl COMMAND replan_cli run --world wall-gap --planner ompl:RRTConnect --quiet)
  set_tests_properties(cli.without_ompl PROPERTIES PASS_REGULAR_EXPRESSION "built without OMPL")
endif()
if(NOT REPLAN_VIEWER_ENABLED)
  add_test(NAME cli.without_viewer COMMAND replan_cli arm view ${CMAKE_CURRENT_SOURCE_DIR}/data/arm_trace_small.json
                                           --out ${CMAKE_CURRENT_BINARY_DIR}/without_viewer_page.html)
  set_tests_properties(cli.without_viewer PROPERTIES PASS_REGULAR_EXPRESSION "built without the viewer")
endif()

# The arm-trace viewer page in headless Chromium (runs, reports no error, draws the robot); only
# where replan has the viewer and Debian's chromium is installed (scripts/install-deps.sh).
find_program(REPLAN_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
if(REPLAN_VIEWER_ENABLED AND REPLAN_CHROMIUM_EXECUTABLE)
  add_test(NAME viewer.headless_chromium
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_headless_chromium.py
                   --replan $<TARGET_FILE:replan_cli> --chromium ${REPLAN_CHROMIUM_EXECUTABLE}
                   --trace ${CMAKE_CURRENT_SOURCE_DIR}/data/arm_trace_small.json
                   --work-dir ${CMAKE_CURRENT_BINARY_DIR}/viewer_headless_chromium)
  set_tests_properties(viewer.headless_chromium PROPERTIES TIMEOUT 600)
  # The same checks on a real run: the trace `replan arm demo` writes, with its cloud.
  set(_demo_trace ${CMAKE_CURRENT_BINARY_DIR}/viewer_demo/demo.trace.json)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/viewer_demo)
  add_test(NAME viewer.demo_trace
           COMMAND replan_cli arm demo --scenario swinging-sphere --seed 2 --iterations 100 --record-cloud
                   --trace ${_demo_trace})
  set_tests_properties(viewer.demo_trace PROPERTIES FIXTURES_SETUP viewer_demo_trace)
  add_test(NAME viewer.headless_chromium_demo
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_headless_chromium.py
                   --replan $<TARGET_FILE:replan_cli> --chromium ${REPLAN_CHROMIUM_EXECUTABLE}
                   --trace ${_demo_trace} --work-dir ${CMAKE_CURRENT_BINARY_DIR}/viewer_headless_chromium_demo)
  set_tests_properties(viewer.headless_chromium_demo PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED viewer_demo_trace)
elseif(REPLAN_VIEWER_ENABLED)
  message(STATUS "chromium not found: the viewer's headless browser test is not registered")
endif()

# The Python module: pytest files under python/tests (one test each, so they run in parallel;
# none measures speed, so none needs the machine to itself; test_examples.py runs
# examples/python/), against the build tree's package. replan_exact is the tests' exact checker (support/exact_checker.hpp) as
# a module, to re-check paths from Python independently. Only where the module is built and
# Debian's python3-pytest is installed.
if(REPLAN_PYTHON_ENABLED)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_no_pytest EQUAL 0)
    pybind11_add_module(replan_exact MODULE ${CMAKE_CURRENT_SOURCE_DIR}/support/python/exact_module.cpp)
    target_include_directories(replan_exact PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_link_libraries(replan_exact PRIVATE replan::planning replan_warnings)
    set_target_properties(replan_exact PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)
    add_dependencies(replan_tests replan_exact replan_python)
    set(_py_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_BINARY_DIR}/python"
                "PYTHONDONTWRITEBYTECODE=1" "MPLBACKEND=Agg" "REPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    file(GLOB _py_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/tests/test_*.py)
    foreach(t IN LISTS _py_tests)
      get_filename_component(_stem ${t} NAME_WE)
      add_test(NAME python.${_stem} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(python.${_stem} PROPERTIES ENVIRONMENT "${_py_env}" LABELS python TIMEOUT 600)
    endforeach()
  else()
    message(STATUS "python3-pytest missing: the Python module's tests are not registered")
  endif()
endif()

# The sources follow .clang-format (clang-format 14, which scripts/install-deps.sh installs);
# only in a git checkout, since the check lists the files git tracks.
find_program(REPLAN_CLANG_FORMAT NAMES clang-format-14)
if(REPLAN_CLANG_FORMAT AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME lint.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
endif()

# Labels: unit (the GoogleTest suites: ctest -L unit, well under a minute), unit-collision
# (the part the other x86-64 levels build; one label, since gtest_discover_tests cannot set
# two, that -L unit and -L collision both select), cli (the command end to end), slow (builds of their
# own), browser (headless Chromium), lint (the source format).
get_property(REPLAN_SCRIPT_TESTS DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS REPLAN_SCRIPT_TESTS)
  if(t MATCHES "^(cli|cli_error|experiment_cli)\\.")
    set_property(TEST ${t} APPEND PROPERTY LABELS cli)
  elseif(t MATCHES "^(install|build)\\.")
    set_property(TEST ${t} APPEND PROPERTY LABELS slow)
  elseif(t MATCHES "^lint\\.")
    set_property(TEST ${t} APPEND PROPERTY LABELS lint)
  elseif(t MATCHES "^viewer\\.")
    set_property(TEST ${t} APPEND PROPERTY LABELS browser)
  endif()
endforeach()
