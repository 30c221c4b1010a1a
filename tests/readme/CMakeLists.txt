# The README's numbers, recomputed by the shipped lawsim (numbers.tsv): a quoted figure that
# drifts from what the laws give fails the test; and its plant table, from the shipped reports.
if(TARGET lawsim)
  add_executable(readme_tests test_readme_numbers.cpp)
  target_include_directories(readme_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
  target_link_libraries(readme_tests PRIVATE fmt::fmt GTest::gtest_main lawgen_warnings)
  target_compile_definitions(readme_tests PRIVATE
    LAWSIM_EXE="$<TARGET_FILE:lawsim>"
    README_PATH="${PROJECT_SOURCE_DIR}/README.md"
    README_NUMBERS="${CMAKE_CURRENT_SOURCE_DIR}/numbers.tsv"
    LAWGEN_BAD_INPUTS="${PROJECT_SOURCE_DIR}/tests/generator/bad_inputs/cases.txt"
    LAWRUN_BAD_SCENARIOS="${PROJECT_SOURCE_DIR}/tests/runtime/bad_scenarios/expected.tsv")
  add_dependencies(readme_tests lawsim)
  lawgen_discover_tests(readme_tests LABELS cli numeric quick)
endif()

# The README's region figures for flat backstepping, recomputed by the shipped lawrun on the
# shipped grid (release only: thousands of runs).
if(TARGET lawrun)
  add_executable(readme_region_tests test_readme_regions.cpp)
  target_include_directories(readme_region_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
  target_link_libraries(readme_region_tests PRIVATE GTest::gtest_main lawgen_warnings)
  target_compile_definitions(readme_region_tests PRIVATE LAWRUN_EXE="$<TARGET_FILE:lawrun>"
                             README_PATH="${PROJECT_SOURCE_DIR}/README.md"
                             LAWGEN_SCENARIOS="${PROJECT_SOURCE_DIR}/examples/pvtol/scenarios.toml")
  add_dependencies(readme_region_tests lawrun)
  lawgen_discover_tests(readme_region_tests LABELS numeric plants slow TIMEOUT 900)
endif()

# The README's plant table, recomputed from the shipped derivation reports.
add_executable(readme_plant_tests test_readme_plants.cpp)
target_include_directories(readme_plant_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
target_link_libraries(readme_plant_tests PRIVATE GTest::gtest_main lawgen_warnings)
target_compile_definitions(readme_plant_tests PRIVATE README_PATH="${PROJECT_SOURCE_DIR}/README.md"
                           LAWGEN_GENERATED_DIR="${LAWGEN_GENERATED_DIR}")
lawgen_discover_tests(readme_plant_tests LABELS quick)
