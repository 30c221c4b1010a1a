# docs/ against the code: every key the TOML readers accept is on docs/spec.md or
# docs/scenario.md, every option of the shipped tools' --help on docs/cli.md.
if(TARGET lawgen AND TARGET lawsim AND TARGET lawrun)
  add_executable(docs_tests test_docs_complete.cpp)
  target_include_directories(docs_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
  target_link_libraries(docs_tests PRIVATE GTest::gtest_main lawgen_warnings)
  target_compile_definitions(docs_tests PRIVATE
    LAWGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LAWGEN_EXE="$<TARGET_FILE:lawgen>"
    LAWSIM_EXE="$<TARGET_FILE:lawsim>"
    LAWRUN_EXE="$<TARGET_FILE:lawrun>")
  add_dependencies(docs_tests lawgen lawsim lawrun)
  lawgen_discover_tests(docs_tests LABELS cli quick)
endif()
