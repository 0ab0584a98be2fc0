# Programs that use an installed replan (each is built and run by the test
# install.consumer_builds_and_runs): cmake -S examples -B build/examples
#   -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.22)
project(replan_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(replan REQUIRED)
add_executable(plan_one_query plan_one_query.cpp)
target_link_libraries(plan_one_query PRIVATE replan::catalog)        # 2D simulation, planners by name
add_executable(arm_check_and_plan arm_check_and_plan.cpp)
target_link_libraries(arm_check_and_plan PRIVATE replan::benchmarks)  # MotionBenchMaker requests
add_executable(custom_checker custom_checker.cpp)
target_link_libraries(custom_checker PRIVATE replan::planning)     # header-only: planners, spaces
add_executable(arm_plan arm_plan.cpp)
target_link_libraries(arm_plan PRIVATE replan::arm replan::benchmarks)  # arm planners; MotionBenchMaker requests
# The README's quick start, extracted by the install test (tests/package/install_consumer.cmake).
if(README_EXAMPLE)
  add_executable(readme_example ${README_EXAMPLE})
  target_link_libraries(readme_example PRIVATE replan::catalog)
endif()
