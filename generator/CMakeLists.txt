# The generator: a library (lawgen_core) holding the pipeline, spec -> model -> transforms ->
# laws -> checks -> emit, and the `lawgen` command on top of it.
add_library(lawgen_core STATIC
  spec/toml_table.cpp
  spec/overrides.cpp
  spec/parameters.cpp
  spec/plant_spec.cpp
  spec/project.cpp
  symbolic/functions.cpp
  symbolic/names.cpp
  symbolic/parse.cpp
  symbolic/scope.cpp
  symbolic/lie.cpp
  symbolic/traverse.cpp
  symbolic/evaluate.cpp
  model/plant.cpp
  model/lagrange.cpp
  model/integrator_chain.cpp
  laws/strict_feedback.cpp
  laws/linear_form.cpp
  laws/backstepping.cpp
  laws/realize.cpp
  laws/sliding_surface.cpp
  laws/reaching_law.cpp
  laws/derivation.cpp
  laws/step_support.cpp
  laws/steps_transforms.cpp
  laws/steps_laws.cpp
  laws/steps_checks.cpp
  laws/steps_structure.cpp
  laws/steps_lqr.cpp
  laws/steps_swing_up.cpp
  laws/riccati.cpp
  laws/steps_adaptive.cpp
  laws/adaptive.cpp
  laws/recipe_steps.cpp
  laws/thesis_comparison.cpp
  laws/document_claims.cpp
  laws/recipe.cpp
  transforms/working_system.cpp
  transforms/coordinate_change.cpp
  transforms/input_transform.cpp
  transforms/partial_linearization.cpp
  transforms/normal_form.cpp
  check/definiteness.cpp
  check/zero_dynamics.cpp
  check/claims.cpp
  check/identity.cpp
  check/hurwitz.cpp
  check/hurwitz_region.cpp
  check/structure.cpp
  emit/expr_graph.cpp
  emit/cse.cpp
  emit/expr_printer.cpp
  emit/cxx_printer.cpp
  emit/c_printer.cpp
  emit/math_printer.cpp
  emit/function_emitter.cpp
  emit/prepare.cpp
  emit/escape.cpp
  emit/templates.cpp
  emit/output_set.cpp
  emit/codegen.cpp
  emit/identifiers.cpp
  report/derivation_json.cpp
  report/derivation_report.cpp
)
target_include_directories(lawgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(lawgen_core
  PUBLIC PkgConfig::GINAC tomlplusplus::tomlplusplus mstch::mstch Eigen3::Eigen
  PRIVATE fmt::fmt lawgen_warnings)  # fmt: the runtime's JSON writer (derivation.json)
# GiNaC's custom functions register themselves in static initializers: keep them linked.
set_target_properties(lawgen_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(lawgen cli/main.cpp cli/line_diff.cpp)
target_include_directories(lawgen PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(lawgen PRIVATE lawgen_core CLI11::CLI11 lawgen_warnings)
lawgen_path_from_executable(examples_from_build lawgen ${LAWGEN_EXAMPLES_DIR})
lawgen_path_from_executable(templates_from_build lawgen ${LAWGEN_TEMPLATES_DIR})
target_compile_definitions(lawgen PRIVATE
  LAWGEN_VERSION="${PROJECT_VERSION}"
  LAWGEN_EXAMPLES_FROM_BUILD="${examples_from_build}"
  LAWGEN_TEMPLATES_FROM_BUILD="${templates_from_build}")
# Exported as lawgen::lawgen, for lawgen_add_laws in a user's build.
set_target_properties(lawgen PROPERTIES EXPORT_NAME lawgen)
install(TARGETS lawgen EXPORT lawgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
