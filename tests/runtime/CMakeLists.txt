# Tests of the simulation runtime: unit tests of lawsim_core, and tests of the lawsim command line
# built from the same main.cpp against the fixture project in fixtures/ (a spec and two recipes),
# which the build generates with lawgen: the fixture registry has the shape of the shipped one
# because the same generator and templates write both.

add_executable(runtime_tests
  test_rk4.cpp
  test_dopri5.cpp
  test_simulate.cpp
  test_summary.cpp
  test_run_class.cpp
  test_output.cpp)
target_link_libraries(runtime_tests PRIVATE lawsim_core GTest::gtest_main lawgen_warnings)
lawgen_discover_tests(runtime_tests LABELS numeric quick)

set(fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/fixture_generated)
set(fixture_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/dblint.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/recipes/pd.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/recipes/push.toml)
file(GLOB fixture_templates CONFIGURE_DEPENDS ${LAWGEN_TEMPLATES_DIR}/*.mustache)
add_custom_command(
  OUTPUT ${fixture_dir}/registry.hpp ${fixture_dir}/law_table.hpp ${fixture_dir}/dblint/plant.hpp
         ${fixture_dir}/dblint/laws/pd.hpp ${fixture_dir}/dblint/laws/push.hpp
  COMMAND lawgen generate ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/dblint.toml --out ${fixture_dir}
          --templates ${LAWGEN_TEMPLATES_DIR}
  DEPENDS lawgen ${fixture_sources} ${fixture_templates}
  COMMENT "Generating the lawsim test fixture from tests/runtime/fixtures/dblint.toml"
  VERBATIM)
add_custom_target(lawsim_fixture_generated DEPENDS ${fixture_dir}/registry.hpp)
lawsim_add_cli(lawsim_fixture ${fixture_dir})
add_dependencies(lawsim_fixture lawsim_fixture_generated)

add_executable(lawsim_cli_tests test_cli.cpp)
target_link_libraries(lawsim_cli_tests PRIVATE GTest::gtest_main lawgen_warnings)
target_compile_definitions(lawsim_cli_tests PRIVATE LAWSIM_FIXTURE_EXE="$<TARGET_FILE:lawsim_fixture>"
                                                   LAWGEN_VERSION="${PROJECT_VERSION}")
add_dependencies(lawsim_cli_tests lawsim_fixture)
lawgen_discover_tests(lawsim_cli_tests LABELS cli quick)

# lawsim --spec (runtime/jit): the shipped lawsim, lawgen and C++ compiler on the shipped examples.
# The hostile-path, bad-setup, untrusted-cache and concurrency cases are security tests too.
if(TARGET lawsim)
  add_executable(lawsim_spec_tests test_lawsim_spec.cpp)
  target_include_directories(lawsim_spec_tests PRIVATE ${LAWGEN_GENERATED_DIR})  # lawsim's law_table.hpp
  target_link_libraries(lawsim_spec_tests PRIVATE GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawsim_spec_tests PRIVATE
    LAWSIM_EXE="$<TARGET_FILE:lawsim>"
    LAWGEN_EXE="$<TARGET_FILE:lawgen>"
    LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
    LAWGEN_JIT_SOURCES="${PROJECT_SOURCE_DIR}/runtime/jit"
    LAWGEN_BUILD_CXX="${CMAKE_CXX_COMPILER}"
    LAWSIM_SPEC_CACHE="${CMAKE_CURRENT_BINARY_DIR}/lawsim-spec-cache")
  add_dependencies(lawsim_spec_tests lawsim lawgen)
  set(security_cases "LawsimSpec.TwoLawsims*:LawsimSpec.BadSetup*:LawsimSpec.HostilePaths*:LawsimSpec.AnUntrusted*:LawsimSpec.AnInstalled*")
  lawgen_discover_tests(lawsim_spec_tests LABELS cli codegen FILTER "-${security_cases}")
  lawgen_discover_tests(lawsim_spec_tests LABELS cli codegen security FILTER "${security_cases}")
endif()

# lawrun: its library against the generated registry (scenario files, perturbations, region
# grids, metrics, the report's sections, and the real laws' behaviour), and its command line.
if(TARGET lawrun)
  add_executable(lawrun_tests test_lawrun_scenario.cpp test_lawrun_metrics.cpp test_lawrun_laws.cpp
    test_lawrun_perturbations.cpp test_lawrun_region.cpp test_param_constraints.cpp)
  target_link_libraries(lawrun_tests PRIVATE lawrun_lib GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawrun_tests PRIVATE LAWRUN_SCENARIOS="${LAWGEN_EXAMPLES_DIR}/pvtol/scenarios.toml")
  # The real laws' closed loops (test_lawrun_laws.cpp) are long numeric sweeps: release only.
  lawgen_discover_tests(lawrun_tests FILTER "-LawrunLaws.*" LABELS numeric)
  lawgen_discover_tests(lawrun_tests FILTER "LawrunLaws.*" LABELS numeric slow)

  add_executable(lawrun_cli_tests test_lawrun_cli.cpp)
  target_link_libraries(lawrun_cli_tests PRIVATE lawsim_core GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawrun_cli_tests PRIVATE LAWRUN_EXE="$<TARGET_FILE:lawrun>")
  add_dependencies(lawrun_cli_tests lawrun)
  lawgen_discover_tests(lawrun_cli_tests LABELS cli)

  # Shards and merge, GNU parallel, progress and --version: the shipped lawrun on a 20-simulation
  # file, each test a few seconds (the byte-for-byte one draws its figures: ~10 s).
  add_executable(lawrun_shard_tests test_lawrun_shards.cpp test_lawrun_progress.cpp)
  target_link_libraries(lawrun_shard_tests PRIVATE lawrun_lib GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawrun_shard_tests PRIVATE LAWRUN_EXE="$<TARGET_FILE:lawrun>"
                                                        LAWGEN_VERSION="${PROJECT_VERSION}"
                                                        LAWRUN_CLUSTER_SCRIPT="${LAWGEN_EXAMPLES_DIR}/cluster/lawrun-array.sbatch")
  add_dependencies(lawrun_shard_tests lawrun)
  lawgen_discover_tests(lawrun_shard_tests FILTER "LawrunShards.*" LABELS cli)
  lawgen_discover_tests(lawrun_shard_tests FILTER "ProgressTest.*" LABELS cli quick)

  # The real lawrun on the bad-input corpus and on hostile strings: each case bounded in time and
  # memory, and checked to leave the output folder as it was.
  add_executable(lawrun_safety_tests test_lawrun_bad_input.cpp test_lawrun_hostile_strings.cpp
    test_derivation_summary.cpp)
  target_link_libraries(lawrun_safety_tests PRIVATE lawrun_lib GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawrun_safety_tests PRIVATE
    LAWRUN_EXE="$<TARGET_FILE:lawrun>"
    LAWRUN_BAD_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/bad_scenarios"
    LAWRUN_DERIVATION="${LAWGEN_GENERATED_DIR}/report/derivation.json")
  add_dependencies(lawrun_safety_tests lawrun)
  lawgen_discover_tests(lawrun_safety_tests LABELS cli security)

  # A scenario file's `spec` (runtime/jit, as lawsim --spec): the shipped lawrun and lawsim on a
  # copy of the quadrotor's spec. The run compiles it (codegen: the release pass only, as lawsim's
  # --spec tests); the refusals compile nothing and run under the sanitizers too.
  add_executable(lawrun_spec_tests test_lawrun_spec.cpp)
  target_link_libraries(lawrun_spec_tests PRIVATE GTest::gtest_main lawgen_warnings)
  target_compile_definitions(lawrun_spec_tests PRIVATE
    LAWRUN_EXE="$<TARGET_FILE:lawrun>"
    LAWSIM_EXE="$<TARGET_FILE:lawsim>"
    LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
    LAWRUN_SPEC_CACHE="${CMAKE_CURRENT_BINARY_DIR}/lawsim-spec-cache")  # shared with lawsim_spec_tests
  add_dependencies(lawrun_spec_tests lawrun lawsim lawgen)
  lawgen_discover_tests(lawrun_spec_tests FILTER "-LawrunSpec.AScenarioFileNamingASpec*" LABELS cli security)
  lawgen_discover_tests(lawrun_spec_tests FILTER "LawrunSpec.AScenarioFileNamingASpec*" LABELS cli codegen)
endif()
