# Tests of the generator. Exact-answer tests (a derivation must give a known expression),
# randomized checks (generated code against GiNaC's evaluation), reproducibility and bad input.

add_executable(generator_tests
  test_parse.cpp
  test_lagrange.cpp
  test_expr_graph.cpp
  test_lie.cpp
  test_backstepping.cpp
  test_generated_numeric.cpp
  test_cli.cpp
  test_thesis_errata.cpp
  test_design_checks.cpp
)
target_link_libraries(generator_tests PRIVATE lawgen_core GTest::gtest_main lawgen_warnings)
target_include_directories(generator_tests PRIVATE ${LAWGEN_GENERATED_DIR})
target_compile_definitions(generator_tests PRIVATE
  LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
  LAWGEN_GENERATED_DIR="${LAWGEN_GENERATED_DIR}"
  LAWGEN_TEMPLATES_DIR="${LAWGEN_TEMPLATES_DIR}"
  LAWGEN_TEST_SPECS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/specs"
  LAWGEN_BINARY="$<TARGET_FILE:lawgen>")
add_dependencies(generator_tests lawgen)
gtest_discover_tests(generator_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The generated headers compile stand-alone under the strictest warnings, for float and double.
foreach(scalar float double)
  add_test(NAME generated_headers_compile_strict_${scalar}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
            -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
            -Wold-style-cast -Wuseless-cast -Wcast-qual -Wundef -Werror
            -DLAWGEN_TEST_SCALAR=${scalar} -I${LAWGEN_GENERATED_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/instantiate_generated.cpp)
endforeach()
