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
  test_derivation_json.cpp
  test_claim_kinds.cpp
  test_structure.cpp
  test_hurwitz_region.cpp
  test_lqr.cpp
  test_swing_up.cpp
  test_op_budget.cpp
)
target_link_libraries(generator_tests PRIVATE lawgen_core GTest::gtest_main lawgen_warnings)
target_include_directories(generator_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)  # json_parse.hpp
target_compile_definitions(generator_tests PRIVATE
  LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
  LAWGEN_GENERATED_DIR="${LAWGEN_GENERATED_DIR}"
  LAWGEN_TEMPLATES_DIR="${LAWGEN_TEMPLATES_DIR}"
  LAWGEN_TEST_SPECS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/specs"
  LAWGEN_OP_BUDGETS="${CMAKE_CURRENT_SOURCE_DIR}/op_budgets.txt"
  LAWGEN_README_PATH="${PROJECT_SOURCE_DIR}/README.md"
  LAWGEN_EMBEDDING_PATH="${PROJECT_SOURCE_DIR}/docs/embedding.md"
  LAWGEN_BINARY="$<TARGET_FILE:lawgen>")
add_dependencies(generator_tests lawgen)
lawgen_discover_tests(generator_tests FILTER "-*Slow.*" LABELS symbolic)
lawgen_discover_tests(generator_tests FILTER "*Slow.*" LABELS symbolic slow)

# Sliding surfaces by lambda, poles or coefficients and reaching gains by position or name, on the
# small laws of surfaces/chain4.toml (a few seconds, sanitizers included).
add_executable(surface_tests test_surfaces.cpp)
target_link_libraries(surface_tests PRIVATE lawgen_core GTest::gtest_main lawgen_warnings)
target_compile_definitions(surface_tests PRIVATE LAWGEN_SURFACES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/surfaces")
lawgen_discover_tests(surface_tests LABELS symbolic quick)

# Per generated project (its folder and its spec): every generated function against GiNaC, and
# the headers compiling stand-alone under the strictest warnings, for float and double. The
# comparison is a numeric sweep over a whole derivation, release only (label slow); under the
# sanitizers the generated code runs in the floating-point exception tests below.
function(lawgen_generated_project_tests name folder spec)
  add_executable(generated_numeric_${name} test_generated_numeric.cpp test_generated_lqr.cpp)
  target_link_libraries(generated_numeric_${name} PRIVATE lawgen_core GTest::gtest_main lawgen_warnings)
  target_include_directories(generated_numeric_${name} PRIVATE ${folder} ${PROJECT_SOURCE_DIR}/runtime)
  target_compile_definitions(generated_numeric_${name} PRIVATE LAWGEN_NUMERIC_SPEC="${spec}")
  # One translation unit: the headers both files need (GiNaC, the project, the generated registry)
  # are most of their compile time, nine projects over.
  set_target_properties(generated_numeric_${name} PROPERTIES UNITY_BUILD ON)
  lawgen_discover_tests(generated_numeric_${name} PREFIX "${name}." LABELS numeric slow)
  # The double build also defines the extern "C" entry points (LAWGEN_GENERATED_EXTERN_C).
  foreach(scalar float double)
    set(extern_c)
    if(scalar STREQUAL "double")
      set(extern_c -DLAWGEN_GENERATED_EXTERN_C)
    endif()
    add_test(NAME generated_headers_compile_strict_${name}_${scalar}
      COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
              -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
              -Wold-style-cast -Wuseless-cast -Wcast-qual -Wundef -Werror ${extern_c}
              -DLAWGEN_TEST_SCALAR=${scalar} -I${folder}
              ${CMAKE_CURRENT_SOURCE_DIR}/instantiate_generated.cpp)
    set_tests_properties(generated_headers_compile_strict_${name}_${scalar} PROPERTIES LABELS "codegen;quick")
  endforeach()
endfunction()

lawgen_generated_project_tests(pvtol ${LAWGEN_GENERATED_DIR} ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml)
lawgen_generated_project_tests(quadrotor ${LAWGEN_GENERATED_DIR}/quadrotor ${LAWGEN_EXAMPLES_DIR}/quadrotor/quadrotor.toml)
# The benchmark plants (each with an LQR law, test_generated_lqr.cpp).
foreach(plant inertia_wheel cartpole acrobot pendubot tora ball_beam furuta)
  lawgen_generated_project_tests(${plant} ${LAWGEN_GENERATED_DIR}/${plant} ${LAWGEN_EXAMPLES_DIR}/${plant}/${plant}.toml)
endforeach()

# Branch-free machine code (generator/emit/cxx_printer.hpp): every generated function of a
# project, compiled by GCC and by clang for float and double at -O0, -O2 and -O3, disassembled;
# any conditional jump fails the test. A compiler that is not installed is reported, not tested.
find_program(LAWGEN_GXX NAMES g++)
find_program(LAWGEN_CLANGXX NAMES clang++ clang++-14)
find_program(LAWGEN_OBJDUMP NAMES objdump)
function(lawgen_object_code_tests name folder)
  foreach(compiler gcc clang)
    set(cxx ${LAWGEN_GXX})
    if(compiler STREQUAL "clang")
      set(cxx ${LAWGEN_CLANGXX})
    endif()
    if(NOT cxx OR NOT LAWGEN_OBJDUMP)
      message(STATUS "object-code tests: no ${compiler} or objdump; ${name} not checked with ${compiler}")
      continue()
    endif()
    foreach(scalar float double)
      set(test generated_object_code_branch_free_${name}_${compiler}_${scalar})
      add_test(NAME ${test}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/object_code/check_branch_free.sh
                ${cxx} ${folder} ${scalar} ${CMAKE_CURRENT_SOURCE_DIR}/instantiate_generated.cpp)
      set_tests_properties(${test} PROPERTIES LABELS "symbolic;codegen" SKIP_RETURN_CODE 77 TIMEOUT 300)
    endforeach()
  endforeach()
endfunction()
lawgen_object_code_tests(pvtol ${LAWGEN_GENERATED_DIR})
lawgen_object_code_tests(quadrotor ${LAWGEN_GENERATED_DIR}/quadrotor)

# Floating-point exceptions (test_fp_exceptions.cpp): every generated function of a project on
# random and singular inputs of its documented domain, FE_INVALID, FE_DIVBYZERO and FE_OVERFLOW
# trapping.
function(lawgen_fp_exception_tests name folder spec)
  add_executable(generated_fp_exceptions_${name} test_fp_exceptions.cpp)
  target_link_libraries(generated_fp_exceptions_${name} PRIVATE lawgen_core GTest::gtest_main lawgen_warnings)
  target_include_directories(generated_fp_exceptions_${name} PRIVATE ${folder})
  target_compile_definitions(generated_fp_exceptions_${name} PRIVATE LAWGEN_NUMERIC_SPEC="${spec}")
  lawgen_discover_tests(generated_fp_exceptions_${name} PREFIX "${name}." LABELS numeric quick)
endfunction()
lawgen_fp_exception_tests(pvtol ${LAWGEN_GENERATED_DIR} ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml)
lawgen_fp_exception_tests(quadrotor ${LAWGEN_GENERATED_DIR}/quadrotor ${LAWGEN_EXAMPLES_DIR}/quadrotor/quadrotor.toml)

# Determinism (determinism/check_determinism.sh): the real lawgen under other working directories,
# locales, MALLOC_PERTURB_, ASLR off, and GiNaC symbol serials shifted by a preloaded library,
# every output compared with the checked-in folder.
add_library(lawgen_test_precreate_symbols MODULE determinism/precreate_symbols.cpp)
target_link_libraries(lawgen_test_precreate_symbols PRIVATE PkgConfig::GINAC lawgen_warnings)
function(lawgen_determinism_test name spec folder labels)
  add_test(NAME generated_determinism_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism/check_determinism.sh
            $<TARGET_FILE:lawgen> ${spec} ${folder} $<TARGET_FILE:lawgen_test_precreate_symbols>)
  set_tests_properties(generated_determinism_${name} PROPERTIES LABELS "${labels}" TIMEOUT 600)
endfunction()
lawgen_determinism_test(pvtol ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml ${LAWGEN_GENERATED_DIR} "symbolic;slow")
lawgen_determinism_test(quadrotor ${LAWGEN_EXAMPLES_DIR}/quadrotor/quadrotor.toml ${LAWGEN_GENERATED_DIR}/quadrotor
                        "symbolic;slow")
# The benchmark plants: their structure reports factor determinants, whose GiNaC form varies.
foreach(plant IN ITEMS cartpole acrobot inertia_wheel tora pendubot ball_beam furuta)
  lawgen_determinism_test(${plant} ${LAWGEN_EXAMPLES_DIR}/${plant}/${plant}.toml ${LAWGEN_GENERATED_DIR}/${plant}
                          "symbolic;slow")
endforeach()

# Security: spec text escaped per target context, and the output folder written all-or-nothing
# and only inside --out; both against the shipped lawgen. The SIGKILL and concurrency tests run
# PVTOL generations many times (about a minute): labelled slow.
add_executable(security_tests test_escape.cpp test_output_set.cpp test_templates.cpp)
target_link_libraries(security_tests PRIVATE lawgen_core GTest::gtest_main lawgen_warnings)
target_compile_definitions(security_tests PRIVATE
  LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
  LAWGEN_GENERATED_DIR="${LAWGEN_GENERATED_DIR}"
  LAWGEN_TEST_SPECS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/specs"
  LAWGEN_TEMPLATES_DIR="${LAWGEN_TEMPLATES_DIR}"
  LAWGEN_TEST_CXX="${CMAKE_CXX_COMPILER}"
  LAWGEN_INSTANTIATE_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/instantiate_generated.cpp"
  LAWGEN_BINARY="$<TARGET_FILE:lawgen>")
add_dependencies(security_tests lawgen)
lawgen_discover_tests(security_tests FILTER "-OutputSetSlow.*" LABELS quick cli security)
lawgen_discover_tests(security_tests FILTER "OutputSetSlow.*" LABELS cli security slow TIMEOUT 900)

# generate --law on the shipped lawgen (a spec of three small laws; the registry of a selection
# compiled); one test derives the whole PVTOL spec: slow.
add_executable(generate_law_tests test_generate_law.cpp)
target_link_libraries(generate_law_tests PRIVATE GTest::gtest_main lawgen_warnings)
target_compile_definitions(generate_law_tests PRIVATE
  LAWGEN_TEST_SPECS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/specs"
  LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
  LAWGEN_GENERATED_DIR="${LAWGEN_GENERATED_DIR}"
  LAWGEN_TEST_CXX="${CMAKE_CXX_COMPILER}"
  LAWGEN_BINARY="$<TARGET_FILE:lawgen>")
add_dependencies(generate_law_tests lawgen)
lawgen_discover_tests(generate_law_tests FILTER "-*Slow.*" LABELS cli quick)
lawgen_discover_tests(generate_law_tests FILTER "*Slow.*" LABELS cli slow)

# The bad-input corpus (bad_inputs/cases.txt) on the real lawgen binary, each case under a timeout
# and a memory cap.
add_executable(bad_input_tests test_bad_inputs.cpp)
# The cases are read at run time; rebuilding on an edit of the table is what refreshes the
# discovered test list.
set_property(SOURCE test_bad_inputs.cpp APPEND PROPERTY OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/cases.txt)
target_link_libraries(bad_input_tests PRIVATE GTest::gtest_main lawgen_warnings)
target_compile_definitions(bad_input_tests PRIVATE
  LAWGEN_EXAMPLES_DIR="${LAWGEN_EXAMPLES_DIR}"
  LAWGEN_TEST_SPECS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/specs"
  LAWGEN_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs"
  LAWGEN_BINARY="$<TARGET_FILE:lawgen>")
add_dependencies(bad_input_tests lawgen)
lawgen_discover_tests(bad_input_tests LABELS cli security quick TIMEOUT 60)

# Two generations of the PVTOL laws, eps = 0.1 and 0.3, each in its own namespace
# (`lawgen generate --namespace`), linked into one program built at -O0, where an ODR violation
# between same-named inline variables would show (two_generations/main.cpp).
set(two_generations ${CMAKE_CURRENT_BINARY_DIR}/two_generations_out)
set(two_generations_headers)
file(GLOB two_generations_inputs CONFIGURE_DEPENDS ${LAWGEN_TEMPLATES_DIR}/*.mustache
     ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml ${LAWGEN_EXAMPLES_DIR}/pvtol/recipes/*.toml)
foreach(gen IN ITEMS a:0.1 b:0.3)
  string(REPLACE ":" ";" gen ${gen})
  list(GET gen 0 name)
  list(GET gen 1 eps)
  set(stamp ${two_generations}/gen_${name}.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    BYPRODUCTS ${two_generations}/gen_${name}/registry.hpp ${two_generations}/gen_${name}/pvtol/laws/flat_bs.hpp
    COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml --out ${two_generations}/gen_${name}
            --templates ${LAWGEN_TEMPLATES_DIR} --namespace gen_${name} --set eps=${eps}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS lawgen ${two_generations_inputs}
    COMMENT "Generating the PVTOL laws with eps = ${eps} in namespace gen_${name}"
    VERBATIM)
  list(APPEND two_generations_headers ${stamp})
endforeach()
add_custom_target(two_generations_generated DEPENDS ${two_generations_headers})
add_executable(two_generations two_generations/main.cpp two_generations/unit_a.cpp two_generations/unit_b.cpp)
add_dependencies(two_generations two_generations_generated)
target_include_directories(two_generations PRIVATE ${two_generations})
target_compile_options(two_generations PRIVATE -O0)
target_link_libraries(two_generations PRIVATE lawgen_warnings)
add_test(NAME TwoGenerations.LinkIntoOneProgram COMMAND two_generations)
set_tests_properties(TwoGenerations.LinkIntoOneProgram PROPERTIES LABELS "quick;numeric" PASS_REGULAR_EXPRESSION "two generations linked: eps 0.1 and 0.3")

# `lawgen generate --fold`: the PVTOL laws with flat_bs's gains and g folded into the code, in
# namespace `folded`, against the shipped parametric flat_bs (folded/test_folded.cpp).
set(folded_out ${CMAKE_CURRENT_BINARY_DIR}/folded_out)
add_custom_command(
  OUTPUT ${folded_out}/folded.stamp
  BYPRODUCTS ${folded_out}/folded/pvtol/laws/flat_bs.hpp
  COMMAND lawgen generate ${LAWGEN_EXAMPLES_DIR}/pvtol/pvtol.toml --out ${folded_out}/folded
          --templates ${LAWGEN_TEMPLATES_DIR} --namespace folded --fold flat_bs.* --fold g
  COMMAND ${CMAKE_COMMAND} -E touch ${folded_out}/folded.stamp
  DEPENDS lawgen ${two_generations_inputs}
  COMMENT "Generating the PVTOL laws with flat_bs's gains and g folded"
  VERBATIM)
add_custom_target(folded_generated DEPENDS ${folded_out}/folded.stamp)
add_executable(folded_tests folded/test_folded.cpp)
add_dependencies(folded_tests folded_generated)
target_include_directories(folded_tests PRIVATE ${folded_out} ${LAWGEN_GENERATED_DIR} ${PROJECT_SOURCE_DIR}/tests/runtime)
target_compile_definitions(folded_tests PRIVATE
  LAWGEN_SHIPPED_FLAT_BS="${LAWGEN_GENERATED_DIR}/pvtol/laws/flat_bs.hpp"
  LAWGEN_FOLDED_FLAT_BS="${folded_out}/folded/pvtol/laws/flat_bs.hpp"
  LAWGEN_README="${PROJECT_SOURCE_DIR}/README.md"
  LAWGEN_EMBEDDING_DOC="${PROJECT_SOURCE_DIR}/docs/embedding.md")
target_link_libraries(folded_tests PRIVATE GTest::gtest_main lawgen_warnings)
lawgen_discover_tests(folded_tests LABELS "numeric;quick;cli")

# The C99 generation (lawgen generate --lang c99). The PVTOL set is checked in (generated/c99):
# bit for bit what the C++ templates compute, in double and float (test_c99_matches_cxx.cpp); its
# headers, and those of every other example generated afresh, compiled as C99 by GCC and clang
# under the strictest warnings (c99/check_c99_headers.sh).
set(LAWGEN_C99_DIR ${LAWGEN_GENERATED_DIR}/c99)
file(GLOB_RECURSE c99_headers CONFIGURE_DEPENDS RELATIVE ${LAWGEN_C99_DIR} ${LAWGEN_C99_DIR}/*.h)
list(SORT c99_headers)
set(c99_all "// Every header of ${LAWGEN_C99_DIR}, written by CMake.\n")
foreach(h IN LISTS c99_headers)
  string(APPEND c99_all "#include \"${h}\"\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/c99_all/c99_all.h CONTENT "${c99_all}")
enable_language(C)
add_library(c99_entry_points OBJECT c99_entry_points.c)
set_target_properties(c99_entry_points PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(c99_entry_points PRIVATE ${LAWGEN_C99_DIR} ${CMAKE_CURRENT_BINARY_DIR}/c99_all)
target_link_libraries(c99_entry_points PRIVATE lawgen_warnings)
add_executable(c99_matches_cxx test_c99_matches_cxx.cpp $<TARGET_OBJECTS:c99_entry_points>)
target_link_libraries(c99_matches_cxx PRIVATE GTest::gtest_main lawgen_warnings m)
target_include_directories(c99_matches_cxx PRIVATE ${LAWGEN_GENERATED_DIR})
lawgen_discover_tests(c99_matches_cxx LABELS "numeric;quick")

find_program(LAWGEN_GCC NAMES gcc)
find_program(LAWGEN_CLANG NAMES clang clang-14)
set(c99_projects pvtol quadrotor cartpole acrobot inertia_wheel tora pendubot ball_beam furuta)
foreach(compiler gcc clang)
  set(cc ${LAWGEN_GCC})
  set(cxx ${LAWGEN_GXX})
  if(compiler STREQUAL "clang")
    set(cc ${LAWGEN_CLANG})
    set(cxx ${LAWGEN_CLANGXX})
  endif()
  if(NOT cc OR NOT cxx)
    message(STATUS "C99 header tests: no ${compiler}; not checked with ${compiler}")
    continue()
  endif()
  foreach(project IN LISTS c99_projects)
    set(test c99_headers_compile_strict_${project}_${compiler})
    if(project STREQUAL "pvtol")
      add_test(NAME ${test} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/c99/check_c99_headers.sh ${cc} ${cxx} ${LAWGEN_C99_DIR})
    else()
      add_test(NAME ${test}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/c99/check_c99_headers.sh ${cc} ${cxx}
                ${CMAKE_CURRENT_BINARY_DIR}/c99_out/${project}_${compiler} $<TARGET_FILE:lawgen>
                ${LAWGEN_EXAMPLES_DIR}/${project}/${project}.toml)
    endif()
    set_tests_properties(${test} PROPERTIES LABELS "codegen;quick" TIMEOUT 120)
  endforeach()
endforeach()

# The C++ generation's extern "C" entry points, called from a C99 host (test_extern_c.cpp).
add_library(extern_c_host OBJECT extern_c_host.c)
set_target_properties(extern_c_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(extern_c_host PRIVATE lawgen_warnings)
add_executable(extern_c_tests test_extern_c.cpp extern_c_entry_points.cpp $<TARGET_OBJECTS:extern_c_host>)
target_include_directories(extern_c_tests PRIVATE ${LAWGEN_GENERATED_DIR})
target_link_libraries(extern_c_tests PRIVATE GTest::gtest_main lawgen_warnings)
lawgen_discover_tests(extern_c_tests LABELS "numeric;quick")

# The C99 generation branch-free in machine code, as the C++ one (object_code/): GCC and clang at
# -O0, -O2 and -O3 with -fno-math-errno.
foreach(compiler gcc clang)
  set(cc ${LAWGEN_GCC})
  if(compiler STREQUAL "clang")
    set(cc ${LAWGEN_CLANG})
  endif()
  if(NOT cc OR NOT LAWGEN_OBJDUMP)
    continue()
  endif()
  add_test(NAME c99_object_code_branch_free_pvtol_${compiler}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/c99/check_c99_branch_free.sh ${cc} ${LAWGEN_C99_DIR})
  set_tests_properties(c99_object_code_branch_free_pvtol_${compiler} PROPERTIES LABELS "symbolic;codegen"
                       SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
