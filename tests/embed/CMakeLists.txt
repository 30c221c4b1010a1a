# examples/embed_c and examples/embed_cpp as a user builds them (their own CMakeLists, with GCC
# and with clang, -Werror -pedantic), run, and compared with the shipped lawsim on the same loop
# (test_embed.cpp); a copy of embed_c with a wrong index constant must fail the comparison.
# Compiles projects: codegen.
if(TARGET lawsim)
  find_program(LAWGEN_EMBED_GCC NAMES gcc)
  find_program(LAWGEN_EMBED_GXX NAMES g++)
  find_program(LAWGEN_EMBED_CLANG NAMES clang clang-14)
  find_program(LAWGEN_EMBED_CLANGXX NAMES clang++ clang++-14)
  add_executable(embed_tests test_embed.cpp)
  target_include_directories(embed_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
  target_link_libraries(embed_tests PRIVATE GTest::gtest_main lawgen_warnings)
  target_compile_definitions(embed_tests PRIVATE
    CMAKE_EXE="${CMAKE_COMMAND}"
    LAWSIM_BINARY="$<TARGET_FILE:lawsim>"
    EMBED_C_DIR="${PROJECT_SOURCE_DIR}/examples/embed_c"
    EMBED_CPP_DIR="${PROJECT_SOURCE_DIR}/examples/embed_cpp"
    LAWGEN_GENERATED_DIR="${LAWGEN_GENERATED_DIR}"
    GCC="${LAWGEN_EMBED_GCC}" GXX="${LAWGEN_EMBED_GXX}" CLANG="${LAWGEN_EMBED_CLANG}" CLANGXX="${LAWGEN_EMBED_CLANGXX}")
  add_dependencies(embed_tests lawsim)
  lawgen_discover_tests(embed_tests LABELS codegen numeric cli TIMEOUT 300)
endif()
