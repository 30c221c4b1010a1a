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
