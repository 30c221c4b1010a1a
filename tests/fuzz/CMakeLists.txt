# libFuzzer targets: the expression parser, spec loading (lawgen) and scenario loading (lawrun,
# against the real generated registry). Built by the `fuzz` preset (clang, LAWGEN_FUZZ=ON: ASan,
# UBSan and coverage everywhere); `scripts/run-tests.sh --fuzz S` builds them and runs each for
# S seconds from its seed corpus in corpus/<name>/ (CI: 60 s). A longer run, by hand:
#   build-fuzz/tests/fuzz/fuzz_parse -max_total_time=3600 -timeout=10 -rss_limit_mb=2048 \
#     /tmp/fuzz-parse tests/fuzz/corpus/parse
# (new inputs go to the first folder, the seeds stay as they are; a crash is written to
# build-fuzz/tests/fuzz/crash-*, to be added to the seeds once fixed).
set(LAWGEN_FUZZ_SECONDS 60 CACHE STRING "How long each fuzzer runs under ctest")

add_executable(fuzz_parse fuzz_parse.cpp)
add_executable(fuzz_spec fuzz_spec.cpp)
target_link_libraries(fuzz_parse PRIVATE lawgen_core lawgen_warnings)
target_link_libraries(fuzz_spec PRIVATE lawgen_core lawgen_warnings)
set(fuzzers fuzz_parse:parse fuzz_spec:spec)
if(TARGET lawrun_lib)
  add_executable(fuzz_scenario fuzz_scenario.cpp)
  target_include_directories(fuzz_scenario PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
  target_link_libraries(fuzz_scenario PRIVATE lawrun_lib lawgen_warnings)
  list(APPEND fuzzers fuzz_scenario:scenario)
endif()

foreach(entry ${fuzzers})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 target)
  list(GET parts 1 corpus)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${corpus})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${target}
    COMMAND ${target} -max_total_time=${LAWGEN_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
  math(EXPR limit "${LAWGEN_FUZZ_SECONDS} + 300")
  set_tests_properties(${target} PROPERTIES LABELS "fuzz;security" TIMEOUT ${limit}
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizer/lsan.supp")
endforeach()
