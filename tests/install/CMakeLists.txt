# The installed package as a user gets it: `cmake --install` of this build into a temporary
# prefix, every file the install must hold, the tools run from the prefix (and from a copy of it
# elsewhere) on the prefix's own resources, and a project outside this tree (outside_project/)
# configured with find_package(lawgen), built with the system compiler and compared with the
# installed lawsim; and a C-only project (outside_c_project/) built on one law generated as C99
# (lawgen_add_laws LANG c99 LAWS). Compiles projects: codegen;slow.

if(TARGET lawsim AND TARGET lawrun)
  add_executable(install_tests test_install.cpp)
  target_include_directories(install_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
  target_link_libraries(install_tests PRIVATE GTest::gtest_main lawgen_warnings)
  target_compile_definitions(install_tests PRIVATE
    CMAKE_EXE="${CMAKE_COMMAND}"
    LAWGEN_BUILD_DIR="${PROJECT_BINARY_DIR}"
    LAWGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OUTSIDE_PROJECT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/outside_project"
    OUTSIDE_C_PROJECT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/outside_c_project")
  # The test installs what the build made: the tools must be built first.
  add_dependencies(install_tests lawgen lawsim lawrun)
  lawgen_discover_tests(install_tests LABELS codegen slow TIMEOUT 900)
endif()
