# Plant-level behaviour: generated laws in closed loop with their plants, asserted as invariants
# of whole runs (settles, stays bounded, keeps theta in range), never as pointwise traces.
function(lawgen_plant_test name source generated_folder)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lawsim_core GTest::gtest_main lawgen_warnings)
  target_include_directories(${name} PRIVATE ${generated_folder} ${CMAKE_CURRENT_SOURCE_DIR})
  lawgen_discover_tests(${name} LABELS plants numeric slow TIMEOUT 900)
endfunction()

lawgen_plant_test(pvtol_flat_tests test_pvtol_flat.cpp ${LAWGEN_GENERATED_DIR})
lawgen_plant_test(quadrotor_flat_tests test_quadrotor_flat.cpp ${LAWGEN_GENERATED_DIR}/quadrotor)
lawgen_plant_test(pvtol_adaptive_tests test_pvtol_adaptive.cpp ${LAWGEN_GENERATED_DIR})
lawgen_plant_test(inertia_wheel_flat_tests test_inertia_wheel_flat.cpp ${LAWGEN_GENERATED_DIR}/inertia_wheel)
lawgen_plant_test(cartpole_swing_up_tests test_cartpole_swing_up.cpp ${LAWGEN_GENERATED_DIR}/cartpole)
target_compile_definitions(cartpole_swing_up_tests PRIVATE LAWGEN_README="${PROJECT_SOURCE_DIR}/README.md")
