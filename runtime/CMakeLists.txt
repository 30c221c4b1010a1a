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
