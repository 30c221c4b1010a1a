# Benchmarks of issue 12 (Google Benchmark): generated code and lawgen's runtime against
# hand-written references, with the ratios printed by each binary. Not run by ctest as timings:
# the <binary>_smoke tests (label quick) only run each binary briefly, so that they cannot rot.
# bench/run.sh runs them all and adds the peers (scipy) when installed.

# lawgen_add_bench(<target> <source> <flags>...): a benchmark binary built with <flags> after the
# build type's own (the last -O wins), which it prints with its results.
function(lawgen_add_bench target source)
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR} ${LAWGEN_GENERATED_DIR})
  target_link_libraries(${target} PRIVATE lawsim_core benchmark::benchmark lawgen_warnings)
  # The generated laws are branch-free only without errno (see their headers).
  target_compile_options(${target} PRIVATE ${ARGN} -fno-math-errno)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  string(REPLACE ";" " " flags "${CMAKE_CXX_FLAGS_${build_type}} ${ARGN} -fno-math-errno")
  target_compile_definitions(${target} PRIVATE LAWGEN_BENCH_FLAGS="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${flags}")
endfunction()

lawgen_add_bench(bench_law_O2 bench_law.cpp -O2)
lawgen_add_bench(bench_law_O3_native bench_law.cpp -O3 -march=native)
lawgen_add_bench(bench_loop bench_loop.cpp -O2)

# A short run of each binary: its agreement checks before timing, every benchmark once and the
# ratios (exit status 1 if one could not be formed). About 4 s in all in release; left out of
# the sanitizer build, where it would take several times that for code (the runtime's loops)
# that tests/ already runs under the sanitizers.
if(LAWGEN_BUILD_TESTS AND NOT LAWGEN_SANITIZE)
  foreach(target bench_law_O2 bench_law_O3_native bench_loop)
    add_test(NAME ${target}_smoke COMMAND ${target} --benchmark_min_time=0.01)
    set_tests_properties(${target}_smoke PROPERTIES LABELS "quick;numeric" TIMEOUT 60)
  endforeach()
endif()
