# lawgen_add_laws(<target> SPEC <file> [OUT <dir>] [NAMESPACE <ns>] [LANG cxx|c99] [LAWS <law> ...]
#                 [SET name=value ...] [FOLD <name> ...])
#
# Generates the laws of the lawgen spec <file> into <dir> (default
# ${CMAKE_CURRENT_BINARY_DIR}/lawgen/<target>) and regenerates them at build time whenever the
# spec, a recipe or included file it reads, a template or lawgen itself changes. <target> gets
# <dir> as an include directory (#include "registry.hpp", "<plant>/laws/<law>.hpp") and links
# lawgen::runtime. SET passes `--set name=value` to lawgen (a parameter's default). NAMESPACE
# sets the generated code's outer namespace (and macro prefix), default the spec's [output]
# namespace or lawgen_generated: give each generation its own to link several into one program.
# LANG passes `--lang` (default: the spec's [output] lang, else cxx); a C99 generation
# ("<plant>/laws/<law>.h") links the math library instead of lawgen::runtime, so that a C target
# can use it. LAWS passes `--law` for each name (pvtol.flat_bs, or flat_bs when unambiguous):
# only those laws and the plants they need are generated (for C++ with a registry of just those).
# FOLD passes `--fold` for each name (c1, flat_bs.c1, flat_bs.*): those parameters are constants
# in the laws' code (fixed-gain firmware).
#
# The laws are generated once at configure time, so that the generated file names are known to
# the build (they depend on the recipes); lawgen writes only files whose content changed, so a
# build after that does no more work. The build-time command writes a depfile listing everything
# lawgen read, for a stamp file touched after each generation (the generated files keep their
# times when unchanged, so they cannot serve as the rule's output). When a regeneration changes the set of files (a recipe gained a law), the changed
# MANIFEST makes CMake re-run, which updates the list.
if(POLICY CMP0116)
  cmake_policy(SET CMP0116 NEW)  # depfile paths relative to the current binary folder, or absolute
endif()

function(lawgen_add_laws target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SPEC;OUT;NAMESPACE;LANG" "SET;LAWS;FOLD")
  if(arg_UNPARSED_ARGUMENTS OR arg_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "lawgen_add_laws(${target}): unexpected or empty arguments: "
                        "${arg_UNPARSED_ARGUMENTS} ${arg_KEYWORDS_MISSING_VALUES} "
                        "(expected SPEC <file> [OUT <dir>] [NAMESPACE <ns>] [LANG cxx|c99] [LAWS <law> ...] "
                        "[SET name=value ...] [FOLD <name> ...])")
  endif()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "lawgen_add_laws(${target}): no such target; add it first")
  endif()
  if(NOT arg_SPEC)
    message(FATAL_ERROR "lawgen_add_laws(${target}): SPEC <file> is required")
  endif()
  get_filename_component(spec "${arg_SPEC}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT arg_OUT)
    set(arg_OUT "${CMAKE_CURRENT_BINARY_DIR}/lawgen/${target}")
  endif()
  get_filename_component(out "${arg_OUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  set(lawgen_args generate "${spec}" --out "${out}")
  if(arg_NAMESPACE)
    list(APPEND lawgen_args --namespace "${arg_NAMESPACE}")
  endif()
  if(arg_LANG)
    list(APPEND lawgen_args --lang "${arg_LANG}")
  endif()
  foreach(law IN LISTS arg_LAWS)
    list(APPEND lawgen_args --law "${law}")
  endforeach()
  foreach(assignment IN LISTS arg_SET)
    list(APPEND lawgen_args --set "${assignment}")
  endforeach()
  foreach(name IN LISTS arg_FOLD)
    list(APPEND lawgen_args --fold "${name}")
  endforeach()

  get_target_property(lawgen_exe lawgen::lawgen LOCATION)
  execute_process(COMMAND "${lawgen_exe}" ${lawgen_args}
                  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE error)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "lawgen_add_laws(${target}): lawgen failed on ${spec} (exit ${status}):\n${error}")
  endif()
  file(STRINGS "${out}/MANIFEST" manifest REGEX "^[^#]")
  set(outputs "${out}/MANIFEST")
  set(generated_cxx FALSE)  # the spec's [output] lang may choose when LANG does not: C++ has .hpp headers
  foreach(file IN LISTS manifest)
    list(APPEND outputs "${out}/${file}")
    if(file MATCHES "\\.hpp$")
      set(generated_cxx TRUE)
    endif()
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${out}/MANIFEST")

  string(MAKE_C_IDENTIFIER "${target}" name)
  set(stamp "${CMAKE_CURRENT_BINARY_DIR}/lawgen_${name}.stamp")
  set(depfile "${CMAKE_CURRENT_BINARY_DIR}/lawgen_${name}.d")
  add_custom_command(
    OUTPUT "${stamp}"
    BYPRODUCTS ${outputs}
    COMMAND lawgen::lawgen ${lawgen_args} --depfile "${depfile}" --depfile-target "${stamp}"
    COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
    DEPENDS "${spec}" lawgen::lawgen
    DEPFILE "${depfile}"
    COMMENT "lawgen: generating the laws of ${arg_SPEC}"
    VERBATIM)
  add_custom_target(lawgen_${name} DEPENDS "${stamp}")
  add_dependencies(${target} lawgen_${name})

  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PUBLIC)
  endif()
  target_include_directories(${target} ${scope} "${out}")
  if(generated_cxx)
    target_link_libraries(${target} ${scope} lawgen::runtime)
  else()
    target_link_libraries(${target} ${scope} m)  # the C99 headers call libm
  endif()
endfunction()
