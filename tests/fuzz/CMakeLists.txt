# libFuzzer targets, one per input kind (docs/fuzzing.md); added by cmake/fuzz.cmake when
# REPLAN_FUZZ=ON. Each entry NAME:LIBRARY:DICT makes the executable NAME_fuzz from NAME_fuzz.cpp,
# linked to the library it exercises; DICT names tests/fuzz/DICT.dict ("-": none). The seeds are
# tests/fuzz/corpus/NAME/, the regressions tests/fuzz/regressions/NAME/. scripts/fuzz.sh reads
# the list from <build>/tests/fuzz/fuzz_targets.txt; target replan_fuzz builds them all. The ctest
# tests fuzz.<name> (tests/fuzz/fuzz_tests.cmake) replay each seed corpus and its regressions.
set(REPLAN_FUZZ_TARGETS
  world_toml:replan_simulation:toml
  experiment_toml:replan_experiments:toml
  arm_experiment_toml:replan_experiments:toml
  urdf:replan_collision:xml
  srdf:replan_collision:xml
  moveit_scene:replan_collision:yaml
  motion_request:replan_benchmarks:yaml
  scenario_yaml:replan_arm:yaml
  trace_json:replan_simulation:json
  arm_trace_json:replan_viewer:json
  results_db:replan_experiments:-)

add_custom_target(replan_fuzz)
set(manifest "")
foreach(entry IN LISTS REPLAN_FUZZ_TARGETS)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 library)
  list(GET entry 2 dict)
  add_executable(${name}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_options.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${library} replan_warnings)
  target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  # Relative world and scenario files in the experiment inputs resolve against tests/data.
  target_compile_definitions(${name}_fuzz PRIVATE REPLAN_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  add_dependencies(replan_fuzz ${name}_fuzz)
  string(APPEND manifest "${name} $<TARGET_FILE:${name}_fuzz> ${dict}\n")
  set_property(GLOBAL APPEND PROPERTY REPLAN_FUZZ_TARGET_NAMES ${name})
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.txt CONTENT "${manifest}")
