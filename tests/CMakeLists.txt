find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB REPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(replan_tests ${REPLAN_TEST_SOURCES})
target_link_libraries(replan_tests PRIVATE replan::replan GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_definitions(replan_tests PRIVATE
  REPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REPLAN_CLI="$<TARGET_FILE:replan_cli>")
add_dependencies(replan_tests replan_cli)
gtest_discover_tests(replan_tests DISCOVERY_TIMEOUT 60)

include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
