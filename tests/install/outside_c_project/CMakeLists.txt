# A user's C project outside lawgen's tree: it finds the installed package, generates one law of
# a spec as C99 at build time (lawgen_add_laws LANG c99 LAWS ...) and builds the installed
# examples/embed_c loop on it with a C compiler only. Built and run by tests/install
# (test_install.cpp); LAWGEN_SPEC names the spec, LAWGEN_EMBED_C the loop's main.c, LAWGEN_FOLD
# (optional) the parameters to fold into the code (lawgen_add_laws FOLD ...).
cmake_minimum_required(VERSION 3.22)
project(lawgen_outside_c_project LANGUAGES C)

find_package(lawgen CONFIG REQUIRED)

add_executable(embed_c "${LAWGEN_EMBED_C}")
set_target_properties(embed_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(embed_c PRIVATE -Wall -Wextra -Werror -pedantic)
set(fold)
if(LAWGEN_FOLD)
  set(fold FOLD ${LAWGEN_FOLD})
endif()
lawgen_add_laws(embed_c SPEC "${LAWGEN_SPEC}" OUT "${CMAKE_CURRENT_BINARY_DIR}/laws" LANG c99 LAWS flat_bs ${fold})
