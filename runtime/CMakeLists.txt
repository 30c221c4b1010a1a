# The simulation runtime: header-only integrators, closed-loop simulation and output (lawsim_core)
# and the lawsim command-line tool over the generated law registry.

add_library(lawsim_core INTERFACE)
target_include_directories(lawsim_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(lawsim_core INTERFACE cxx_std_17)
# fmt for output/ (CSV and JSON writers).
target_link_libraries(lawsim_core INTERFACE Eigen3::Eigen fmt::fmt)

# lawsim_add_cli(<target> <registry dir>) builds lawsim's main.cpp against the registry.hpp in
# <registry dir>; `law_table.hpp` is found in LAWGEN_GENERATED_DIR. The tests use it to build the
# same tool against a fixture registry.
function(lawsim_add_cli target registry_dir)
  add_executable(${target} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/lawsim/main.cpp)
  target_include_directories(${target} PRIVATE ${registry_dir} ${LAWGEN_GENERATED_DIR})
  target_link_libraries(${target} PRIVATE lawsim_core fmt::fmt CLI11::CLI11 lawgen_warnings)
endfunction()

# The generator writes registry.hpp; until it has, there is no lawsim to build (re-run CMake after
# regenerating).
if(EXISTS ${LAWGEN_GENERATED_DIR}/registry.hpp)
  lawsim_add_cli(lawsim ${LAWGEN_GENERATED_DIR})
else()
  message(STATUS "lawsim: ${LAWGEN_GENERATED_DIR}/registry.hpp not generated yet; not building lawsim")
endif()

# lawrun: the batch scenario runner of the default job (examples/pvtol/scenarios.toml), with the
# generated registry linked in. lawrun_lib is all of it but main(), for the tests; it needs only
# law_table.hpp, which is generated too.
if(EXISTS ${LAWGEN_GENERATED_DIR}/registry.hpp)
  find_package(Threads REQUIRED)
  add_library(lawrun_lib STATIC
    lawrun/scenario.cpp
    lawrun/scenario_parse.cpp
    lawrun/scenario_region.cpp
    lawrun/metrics.cpp
    lawrun/runner.cpp
    lawrun/region.cpp
    lawrun/derivation_summary.cpp
    lawrun/report.cpp
    lawrun/report_json.cpp
    lawrun/report_robustness.cpp
    lawrun/report_region.cpp
    lawrun/plots.cpp
    lawrun/output_folder.cpp)
  target_include_directories(lawrun_lib PUBLIC ${LAWGEN_GENERATED_DIR})
  target_link_libraries(lawrun_lib
    PUBLIC lawsim_core
    PRIVATE tomlplusplus::tomlplusplus mstch::mstch Threads::Threads lawgen_warnings)

  add_executable(lawrun lawrun/main.cpp)
  target_link_libraries(lawrun PRIVATE lawrun_lib CLI11::CLI11 lawgen_warnings)
  target_compile_definitions(lawrun PRIVATE LAWRUN_DEFAULT_TEMPLATES="${LAWGEN_TEMPLATES_DIR}/plots")
endif()
