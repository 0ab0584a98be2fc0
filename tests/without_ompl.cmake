# The project builds without OMPL: configures SOURCE_DIR into WORK_DIR with REPLAN_WITH_OMPL=OFF
# (no tests or benchmarks, Debug for a quick compile), builds the library and the CLI, and
# checks that replan's planners run while `ompl:RRTConnect` says replan was built without OMPL.
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)
step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -DCMAKE_BUILD_TYPE=Debug
     -DREPLAN_WITH_OMPL=OFF -DREPLAN_BUILD_TESTS=OFF -DREPLAN_BUILD_BENCHMARKS=OFF)
if(step_out MATCHES "building the OMPL bridge")
  message(FATAL_ERROR "REPLAN_WITH_OMPL=OFF still builds the OMPL bridge")
endif()
step(${CMAKE_COMMAND} --build ${WORK_DIR} --target replan_cli -j 2)
step(${WORK_DIR}/replan run --world wall-gap --planner rrt-connect --runs 2 --quiet)
execute_process(COMMAND ${WORK_DIR}/replan run --world wall-gap --planner ompl:RRTConnect --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "built without OMPL")
  message(FATAL_ERROR "without OMPL, ompl:RRTConnect: expected exit 2 and 'built without OMPL', got ${rc}: ${err}")
endif()
