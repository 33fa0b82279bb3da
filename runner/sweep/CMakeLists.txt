# Gait sweeps (the resumable parallel grid runner and the fish sweep) and
# gait optimization on the grid.
find_package(NLopt REQUIRED)
add_library(finwing_sweep STATIC
  axis.cc
  grid.cc
  journal.cc
  grid_runner.cc
  mpi_context.cc
  steady_state.cc
  experiment.cc
  fish_sweep.cc
  cmd_sweep.cc
  cmd_merge.cc
  ../optimize/surface.cc
  ../optimize/contour_optimum.cc
  ../optimize/linear_fit.cc
  ../optimize/grid_table.cc
  ../optimize/gait_optimization.cc
  ../optimize/gait_oracle.cc
  ../optimize/refine.cc
  ../optimize/adaptive_search.cc
  ../optimize/cmd_optimize.cc
  ../optimize/cmd_plot.cc
)
target_link_libraries(finwing_sweep
  PUBLIC finwing_runner
  PRIVATE finwing_flags Threads::Threads NLopt::nlopt)
set_source_files_properties(../optimize/cmd_plot.cc PROPERTIES
  COMPILE_DEFINITIONS "FINWING_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";FINWING_PYTHON=\"${FINWING_PYTHON}\"")
if(FINWING_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(finwing_sweep PRIVATE MPI::MPI_C)
  target_compile_definitions(finwing_sweep PRIVATE FINWING_HAVE_MPI=1)
endif()
