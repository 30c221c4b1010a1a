# libFuzzer targets (configure with LAWGEN_FUZZ=ON and clang). Run, e.g.:
#   build-fuzz/tests/fuzz/fuzz_parse -max_total_time=120 -timeout=10 -rss_limit_mb=2048 CORPUS_DIR tests/fuzz/corpus/parse
# (the first folder collects new inputs, the seeds stay untouched).
foreach(target fuzz_parse fuzz_spec)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE lawgen_core lawgen_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
