# finwing_compare: the plugin model against the analytic model (and MuJoCo's
# ellipsoid fluid model) on one fish and gait: speeds, turn rates, nose paths;
# `finwing compare`'s report and outputs; `finwing accuracy`'s grid of gaits
# on the sweep's resumable grid runner.
add_library(finwing_compare STATIC
  compare.cc
  compare_outputs.cc
  accuracy_grid.cc
  accuracy_outputs.cc
)
target_link_libraries(finwing_compare
  PUBLIC finwing_run finwing_analytic finwing_sweep
  PRIVATE finwing_flags)

if(FINWING_BUILD_TESTS)
  # The plugin model's mass matrix and accelerations against the analytic
  # model's, link by link, and the whole comparison over the gait matrix.
  foreach(name analytic_mass_matrix_test analytic_acceleration_test)
    finwing_gtest(${name} LABEL model LINK finwing_compare)
  endforeach()
  finwing_gtest(analytic_compare_test LABEL model LINK finwing_compare)
  # The rule at the corners and the centre of `finwing accuracy`'s grid.
  finwing_gtest(accuracy_grid_test LABEL model LINK finwing_compare)
  if(FINWING_SANITIZE)
    foreach(name analytic_compare_test accuracy_grid_test)
      target_compile_definitions(${name} PRIVATE FINWING_SANITIZE=1)
    endforeach()
  endif()
endif()
