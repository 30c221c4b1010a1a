# Tests of the generator. Exact-answer tests (a derivation must give a known expression),
# randomized checks (generated code against GiNaC's evaluation), reproducibility and bad input.

add_executable(generator_tests
  test_parse.cpp
  test_lagrange.cpp
  test_expr_graph.cpp
  test_lie.cpp
  test_backstepping.cpp
  test_cli.cpp
  test_thesis_errata.cpp
  test_design_checks.cpp
  test_adaptive.cpp
)
target_link_libraries(generator_tests PRIVATE lawgen_core GTest::gtest_main lawgen_warnings)
target_compile_definitions(generator_tests PRIVATE
  LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
  LAWGEN_GENERATED_DIR="${LAWGEN_GENERATED_DIR}"
  LAWGEN_TEMPLATES_DIR="${LAWGEN_TEMPLATES_DIR}"
  LAWGEN_TEST_SPECS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/specs"
  LAWGEN_BINARY="$<TARGET_FILE:lawgen>")
add_dependencies(generator_tests lawgen)
gtest_discover_tests(generator_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Per generated project (its folder and its spec): every generated function against GiNaC, and
# the headers compiling stand-alone under the strictest warnings, for float and double.
function(lawgen_generated_project_tests name folder spec)
  add_executable(generated_numeric_${name} test_generated_numeric.cpp)
  target_link_libraries(generated_numeric_${name} PRIVATE lawgen_core GTest::gtest_main lawgen_warnings)
  target_include_directories(generated_numeric_${name} PRIVATE ${folder})
  target_compile_definitions(generated_numeric_${name} PRIVATE LAWGEN_NUMERIC_SPEC="${spec}")
  gtest_discover_tests(generated_numeric_${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  foreach(scalar float double)
    add_test(NAME generated_headers_compile_strict_${name}_${scalar}
      COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
              -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
              -Wold-style-cast -Wuseless-cast -Wcast-qual -Wundef -Werror
              -DLAWGEN_TEST_SCALAR=${scalar} -I${folder}
              ${CMAKE_CURRENT_SOURCE_DIR}/instantiate_generated.cpp)
  endforeach()
endfunction()

lawgen_generated_project_tests(pvtol ${LAWGEN_GENERATED_DIR} ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml)
lawgen_generated_project_tests(quadrotor ${LAWGEN_GENERATED_DIR}/quadrotor ${LAWGEN_EXAMPLES_DIR}/quadrotor/quadrotor.toml)

# The bad-input corpus (bad_inputs/cases.txt) on the real lawgen binary, each case under a timeout
# and a memory cap.
add_executable(bad_input_tests test_bad_inputs.cpp)
target_link_libraries(bad_input_tests PRIVATE GTest::gtest_main lawgen_warnings)
target_compile_definitions(bad_input_tests PRIVATE
  LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
  LAWGEN_TEST_SPECS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/specs"
  LAWGEN_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs"
  LAWGEN_BINARY="$<TARGET_FILE:lawgen>")
add_dependencies(bad_input_tests lawgen)
gtest_discover_tests(bad_input_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
# PROPERTIES above cannot carry a list: the labels are set once ctest has read the discovered tests.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_input_labels.cmake
  "set_tests_properties(\${bad_input_tests_TESTS} PROPERTIES LABELS \"cli;security;quick\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/bad_input_labels.cmake)
