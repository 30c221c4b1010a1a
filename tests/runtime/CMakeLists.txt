# Tests of the simulation runtime: unit tests of lawsim_core, and tests of the lawsim command line
# built from the same main.cpp against the fixture registry in fixtures/.

add_executable(runtime_tests
  test_rk4.cpp
  test_dopri5.cpp
  test_simulate.cpp
  test_summary.cpp
  test_output.cpp)
target_link_libraries(runtime_tests PRIVATE lawsim_core GTest::gtest_main lawgen_warnings)
gtest_discover_tests(runtime_tests)

lawsim_add_cli(lawsim_fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

add_executable(lawsim_cli_tests test_cli.cpp)
target_link_libraries(lawsim_cli_tests PRIVATE GTest::gtest_main lawgen_warnings)
target_compile_definitions(lawsim_cli_tests PRIVATE LAWSIM_FIXTURE_EXE="$<TARGET_FILE:lawsim_fixture>")
add_dependencies(lawsim_cli_tests lawsim_fixture)
gtest_discover_tests(lawsim_cli_tests)

# lawrun: its library against the generated registry (scenario files, perturbations, region
# grids, metrics, the report's sections, and the real laws' behaviour), and its command line.
if(TARGET lawrun)
  add_executable(lawrun_tests test_lawrun_scenario.cpp test_lawrun_metrics.cpp test_lawrun_laws.cpp
    test_lawrun_perturbations.cpp test_lawrun_region.cpp)
  target_link_libraries(lawrun_tests PRIVATE lawrun_lib GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawrun_tests PRIVATE LAWRUN_SCENARIOS="${LAWGEN_EXAMPLES_DIR}/pvtol/scenarios.toml")
  gtest_discover_tests(lawrun_tests)

  add_executable(lawrun_cli_tests test_lawrun_cli.cpp)
  target_link_libraries(lawrun_cli_tests PRIVATE GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawrun_cli_tests PRIVATE LAWRUN_EXE="$<TARGET_FILE:lawrun>")
  add_dependencies(lawrun_cli_tests lawrun)
  gtest_discover_tests(lawrun_cli_tests)

  # The real lawrun on the bad-input corpus and on hostile strings: each case bounded in time and
  # memory, and checked to leave the output folder as it was.
  add_executable(lawrun_safety_tests test_lawrun_bad_input.cpp test_lawrun_hostile_strings.cpp)
  target_link_libraries(lawrun_safety_tests PRIVATE lawrun_lib GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawrun_safety_tests PRIVATE
    LAWRUN_EXE="$<TARGET_FILE:lawrun>"
    LAWRUN_BAD_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/bad_scenarios"
    LAWRUN_DERIVATION="${LAWGEN_GENERATED_DIR}/report/derivation.md")
  add_dependencies(lawrun_safety_tests lawrun)
  # gtest_discover_tests would flatten LABELS "cli;security" into two properties: the labels are
  # set by a file ctest includes after the discovered tests.
  gtest_discover_tests(lawrun_safety_tests TEST_LIST lawrun_safety_test_list)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/lawrun_safety_labels.cmake
    "set_tests_properties(\${lawrun_safety_test_list} PROPERTIES LABELS \"cli;security\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/lawrun_safety_labels.cmake)
endif()
