cmake_minimum_required(VERSION 3.22)
project(lawgen VERSION 0.1.0 DESCRIPTION "Symbolic-to-code generator for nonlinear controller laws" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LAWGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LAWGEN_BUILD_TESTS "Build the test suite" ON)
option(LAWGEN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
# The benchmarks of bench/ need Google Benchmark; without it they are left out.
find_package(benchmark QUIET)
option(LAWGEN_BUILD_BENCH "Build the benchmarks of bench/ (needs Google Benchmark)" ${benchmark_FOUND})

# Project-wide warnings; generated code is compiled stricter still in tests/.
add_library(lawgen_warnings INTERFACE)
target_compile_options(lawgen_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(LAWGEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(LAWGEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LAWGEN_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  # Coverage for libFuzzer in everything the targets call; the targets themselves link the fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(mstch REQUIRED)

# Where the checked-in generated code, the templates and the examples live; the generator and the
# tests are told, so that no path is guessed at run time.
set(LAWGEN_TEMPLATES_DIR ${PROJECT_SOURCE_DIR}/templates)
set(LAWGEN_GENERATED_DIR ${PROJECT_SOURCE_DIR}/generated)
set(LAWGEN_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/examples)

# lawgen_path_from_executable(<var> <target> <path>): <path> relative to the folder <target>'s
# executable is built in. The tools find their resources relative to themselves
# (runtime/output/resource_path.hpp); the build tree's copy is recorded this way, never as an
# absolute path, so that the binaries carry no path of the build machine.
function(lawgen_path_from_executable var target path)
  get_target_property(dir ${target} RUNTIME_OUTPUT_DIRECTORY)
  if(NOT dir)
    set(dir ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  file(RELATIVE_PATH relative ${dir} ${path})
  set(${var} ${relative} PARENT_SCOPE)
endfunction()

add_subdirectory(generator)
add_subdirectory(runtime)

# `cmake --build build --target regenerate` rewrites generated/ from the specs in examples/: the
# PVTOL project at the top of generated/, every other project in a folder of its own, and the
# PVTOL project's C99 variant in generated/c99 (examples/embed_c uses it).
add_custom_target(regenerate
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml --out ${LAWGEN_GENERATED_DIR}
  COMMAND lawgen generate --lang c99 ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml --out ${LAWGEN_GENERATED_DIR}/c99
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/quadrotor/quadrotor.toml --out ${LAWGEN_GENERATED_DIR}/quadrotor
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/cartpole/cartpole.toml --out ${LAWGEN_GENERATED_DIR}/cartpole
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/acrobot/acrobot.toml --out ${LAWGEN_GENERATED_DIR}/acrobot
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/inertia_wheel/inertia_wheel.toml --out ${LAWGEN_GENERATED_DIR}/inertia_wheel
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/tora/tora.toml --out ${LAWGEN_GENERATED_DIR}/tora
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/pendubot/pendubot.toml --out ${LAWGEN_GENERATED_DIR}/pendubot
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/ball_beam/ball_beam.toml --out ${LAWGEN_GENERATED_DIR}/ball_beam
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/furuta/furuta.toml --out ${LAWGEN_GENERATED_DIR}/furuta
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating generated/ from examples/"
  VERBATIM)

# The installed layout (cmake --install build --prefix P): the tools in bin/, the runtime headers
# in include/lawgen/, the templates and examples in share/lawgen/ (where the tools look for them,
# runtime/output/resource_path.hpp), the licenses in share/doc/lawgen/ and the CMake package
# (find_package(lawgen CONFIG): lawgen::runtime, lawgen::lawgen, lawgen_add_laws) in
# lib/cmake/lawgen/.
set(LAWGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/lawgen)
install(DIRECTORY templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lawgen/templates)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lawgen/examples)
install(FILES LICENSE COPYING.GPL-2 DESTINATION ${CMAKE_INSTALL_DOCDIR})
# Also where share/lawgen/templates/LICENSE ("see ../LICENSE") points.
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/lawgen)
install(EXPORT lawgenTargets NAMESPACE lawgen:: DESTINATION ${LAWGEN_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/lawgenConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/lawgenConfig.cmake
  INSTALL_DESTINATION ${LAWGEN_INSTALL_CMAKEDIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lawgenConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lawgenConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lawgenConfigVersion.cmake
  cmake/lawgenAddLaws.cmake DESTINATION ${LAWGEN_INSTALL_CMAKEDIR})

if(LAWGEN_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

if(LAWGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After tests/, so that its smoke tests join theirs; needs the generated registry, as lawsim does.
if(LAWGEN_BUILD_BENCH AND EXISTS ${LAWGEN_GENERATED_DIR}/registry.hpp)
  if(NOT benchmark_FOUND)
    message(FATAL_ERROR "LAWGEN_BUILD_BENCH is ON but Google Benchmark (libbenchmark-dev) was not found")
  endif()
  add_subdirectory(bench)
endif()
