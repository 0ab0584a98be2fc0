# The project builds without OMPL and without the viewer: configures SOURCE_DIR into WORK_DIR
# with REPLAN_WITH_OMPL=OFF and REPLAN_WITH_VIEWER=OFF (no tests or benchmarks, Debug for a quick
# compile; one build covers both options), builds the library and the CLI, and checks that
# replan's planners run while `ompl:RRTConnect` and `arm view` say what replan was built without.
include(${CMAKE_CURRENT_LIST_DIR}/../support/run_step.cmake)
step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -DCMAKE_BUILD_TYPE=Debug
     -DREPLAN_WITH_OMPL=OFF -DREPLAN_WITH_VIEWER=OFF -DREPLAN_WITH_PYTHON=OFF -DREPLAN_BUILD_TESTS=OFF -DREPLAN_BUILD_BENCHMARKS=OFF)
if(step_out MATCHES "building the OMPL bridge")
  message(FATAL_ERROR "REPLAN_WITH_OMPL=OFF still builds the OMPL bridge")
endif()
if(step_out MATCHES "building the arm-trace viewer")
  message(FATAL_ERROR "REPLAN_WITH_VIEWER=OFF still builds the viewer")
endif()
step(${CMAKE_COMMAND} --build ${WORK_DIR} --target replan_cli -j 2)
step(${WORK_DIR}/replan run --world wall-gap --planner rrt-connect --runs 2 --quiet)
execute_process(COMMAND ${WORK_DIR}/replan run --world wall-gap --planner ompl:RRTConnect --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "built without OMPL")
  message(FATAL_ERROR "without OMPL, ompl:RRTConnect: expected exit 2 and 'built without OMPL', got ${rc}: ${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/replan arm view ${SOURCE_DIR}/tests/data/arm_trace_small.json
                        --out ${WORK_DIR}/page.html
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "built without the viewer" OR EXISTS ${WORK_DIR}/page.html)
  message(FATAL_ERROR "without the viewer, arm view: expected exit 2 and 'built without the viewer', got ${rc}: ${err}")
endif()
