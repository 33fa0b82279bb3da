# finwing_optimize: optimal gaits on the constant-speed contours of a sweep
# (Sec. 4.1), linear fits of the optima, refinement and adaptive search on
# the fish sweep; `finwing optimize`'s outputs (gait_study.h).
find_package(NLopt CONFIG REQUIRED)
add_library(finwing_optimize STATIC
  surface.cc
  contour_optimum.cc
  linear_fit.cc
  grid_table.cc
  gait_optimization.cc
  gait_oracle.cc
  refine.cc
  adaptive_search.cc
  study_tables.cc
  study_reruns.cc
  gait_study.cc
)
target_link_libraries(finwing_optimize
  PUBLIC finwing_sweep
  PRIVATE finwing_flags NLopt::nlopt)

if(FINWING_BUILD_TESTS)
  finwing_gtest(sweep_optimize_test LABEL unit LINK finwing_optimize)
endif()
