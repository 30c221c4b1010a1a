# fuzz_scenario: libFuzzer on lawrun's scenario parser (tests/fuzz/fuzz_scenario.cpp) against the
# real generated registry. Included with the other fuzz targets when LAWGEN_FUZZ is on; it needs
# clang, and everything it links instrumented for coverage:
#
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#     -DLAWGEN_FUZZ=ON -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
#   cmake --build build-fuzz --target fuzz_scenario
#   mkdir -p /tmp/fuzz-scenario && build-fuzz/tests/fuzz/scenario/fuzz_scenario \
#     -max_total_time=120 -rss_limit_mb=2048 -timeout=10 /tmp/fuzz-scenario tests/fuzz/corpus/scenario
#
# (new inputs go to the first folder; the seed corpus in tests/fuzz/corpus/scenario stays as it is).
if(TARGET lawrun_lib)
  add_executable(fuzz_scenario ${CMAKE_CURRENT_LIST_DIR}/../fuzz_scenario.cpp)
  target_include_directories(fuzz_scenario PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../../runtime)
  target_link_libraries(fuzz_scenario PRIVATE lawrun_lib lawgen_warnings)
  target_compile_options(fuzz_scenario PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
