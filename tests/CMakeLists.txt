find_package(GTest REQUIRED)
include(GoogleTest)

# Labels (ctest -L / -LE):
#   quick     seconds each: `ctest --preset default -L quick` is the fast subset
#   symbolic  the generator's algebra     numeric  numbers from generated code or the runtime
#   plants    closed-loop sweeps           cli      a shipped executable run as a user runs it
#   security  hostile input and interrupted writes
#   codegen   compiles generated code with the system compiler (the build's sanitizers play no part)
#   slow      minutes, many processes, or a long numeric sweep: run in the release pass only
#
# lawgen_discover_tests(<target> LABELS <label>... [TIMEOUT <s>] [FILTER <gtest filter>] [PREFIX <p>])
# gtest_discover_tests cannot carry a list in PROPERTIES (LABELS "a;b" becomes LABELS a and a
# property b), so the labels are set by a file that ctest includes after the discovered tests.
#
# The sanitizer build runs only what is memory-relevant: CMakePresets.json's sanitize test preset
# leaves out these labels, and a test binary that holds nothing else is not even built there.
set(LAWGEN_RELEASE_ONLY_LABELS slow plants codegen)
function(lawgen_discover_tests target)
  cmake_parse_arguments(arg "" "TIMEOUT;FILTER;PREFIX" "LABELS" ${ARGN})
  if(LAWGEN_SANITIZE)
    set(release_only FALSE)
    foreach(label IN LISTS arg_LABELS)
      if(label IN_LIST LAWGEN_RELEASE_ONLY_LABELS)
        set(release_only TRUE)
      endif()
    endforeach()
    get_property(sanitizer_runs TARGET ${target} PROPERTY LAWGEN_SANITIZER_RUNS)
    if(release_only)
      if(NOT sanitizer_runs)
        set_property(TARGET ${target} PROPERTY EXCLUDE_FROM_ALL TRUE)
      endif()
      return()
    endif()
    set_property(TARGET ${target} PROPERTY LAWGEN_SANITIZER_RUNS TRUE)
    set_property(TARGET ${target} PROPERTY EXCLUDE_FROM_ALL FALSE)
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 600)
  endif()
  string(MAKE_C_IDENTIFIER "${target}_${arg_FILTER}" list)
  set(extra)
  if(arg_FILTER)
    list(APPEND extra TEST_FILTER "${arg_FILTER}")
  endif()
  if(arg_PREFIX)
    list(APPEND extra TEST_PREFIX "${arg_PREFIX}")
  endif()
  gtest_discover_tests(${target} ${extra} TEST_LIST ${list} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${arg_TIMEOUT})
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${list}_labels.cmake)
  file(WRITE ${labels_file} "set_tests_properties(\${${list}} PROPERTIES LABELS \"${arg_LABELS}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

add_subdirectory(runtime)
add_subdirectory(generator)
add_subdirectory(plants)
add_subdirectory(smoke)
add_subdirectory(readme)
add_subdirectory(docs)
add_subdirectory(install)
add_subdirectory(embed)
