find_package(benchmark REQUIRED)
file(GLOB REPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(replan_bench ${REPLAN_BENCH_SOURCES})
target_link_libraries(replan_bench PRIVATE replan::replan replan_warnings benchmark::benchmark
                      benchmark::benchmark_main)
target_compile_definitions(replan_bench PRIVATE REPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The deadline probe and the shared test problems (tests/support/) measure the same way here.
target_include_directories(replan_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
