# One ctest test per fuzz target, fuzz.<name>: every seed of tests/fuzz/corpus/<name>/ and every
# regression of tests/fuzz/regressions/<name>/ run once (libFuzzer -runs=0 over the folders, no
# mutation, nothing written). A clean error or a valid object passes; a crash, a sanitizer report,
# an input over 10 s or an allocation over 256 MB fails. Included by tests/CMakeLists.txt when
# REPLAN_FUZZ=ON (the asan preset); scripts/fuzz.sh does the fuzzing itself.
get_property(names GLOBAL PROPERTY REPLAN_FUZZ_TARGET_NAMES)
foreach(name IN LISTS names)
  set(folders ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${name})
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/${name})
    list(APPEND folders ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/${name})
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${name}_fuzz -runs=0 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=256 ${folders})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
