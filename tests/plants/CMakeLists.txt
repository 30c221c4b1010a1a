# Plant-level behaviour: generated laws in closed loop with their plants, asserted as invariants
# of whole runs (settles, stays bounded, keeps theta in range), never as pointwise traces.
# An optional fourth argument prefixes the test names (one source built for several plants).
function(lawgen_plant_test name source generated_folder)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lawsim_core GTest::gtest_main lawgen_warnings)
  target_include_directories(${name} PRIVATE ${generated_folder} ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/tests/runtime)  # folded_text.hpp
  set(prefix)
  if(ARGC GREATER 3)
    set(prefix PREFIX "${ARGV3}")
  endif()
  lawgen_discover_tests(${name} LABELS plants numeric slow TIMEOUT 900 ${prefix})
endfunction()

lawgen_plant_test(pvtol_flat_tests test_pvtol_flat.cpp ${LAWGEN_GENERATED_DIR})
lawgen_plant_test(quadrotor_flat_tests test_quadrotor_flat.cpp ${LAWGEN_GENERATED_DIR}/quadrotor)
lawgen_plant_test(pvtol_adaptive_tests test_pvtol_adaptive.cpp ${LAWGEN_GENERATED_DIR})
lawgen_plant_test(inertia_wheel_flat_tests test_inertia_wheel_flat.cpp ${LAWGEN_GENERATED_DIR}/inertia_wheel)
# The energy swing-ups, one binary per plant (its own generated registry); `travel` bounds the
# actuated coordinate on the way up (the cart's track, m; the arm's angle, rad).
foreach(swing cartpole:3.0 furuta:6.0)
  string(REPLACE ":" ";" swing ${swing})
  list(GET swing 0 plant)
  list(GET swing 1 travel)
  lawgen_plant_test(${plant}_swing_up_tests test_swing_up.cpp ${LAWGEN_GENERATED_DIR}/${plant} "${plant}.")
  target_compile_definitions(${plant}_swing_up_tests PRIVATE LAWGEN_SWING_LAW="${plant}.swing_up"
                             LAWGEN_SWING_TRAVEL=${travel} LAWGEN_README="${PROJECT_SOURCE_DIR}/README.md")
endforeach()
