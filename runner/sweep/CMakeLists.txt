# finwing_sweep: experiments (TOML), their gait grids, the resumable
# parallel grid runner (threads, MPI, shards) and the fish sweep with
# steady-state detection; `finwing sweep` (experiment_sweep.h) and
# `finwing merge` (shard_merge.h).
add_library(finwing_sweep STATIC
  axis.cc
  grid.cc
  journal.cc
  grid_runner.cc
  mpi_context.cc
  steady_state.cc
  experiment.cc
  fish_sweep.cc
  sweep_folder.cc
  experiment_sweep.cc
  shard_merge.cc
)
target_link_libraries(finwing_sweep
  PUBLIC finwing_run finwing_output finwing_models
  PRIVATE finwing_flags Threads::Threads)
if(FINWING_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(finwing_sweep PRIVATE MPI::MPI_C)
  target_compile_definitions(finwing_sweep PRIVATE FINWING_HAVE_MPI=1)
endif()

if(FINWING_BUILD_TESTS)
  finwing_gtest(sweep_axis_test LABEL unit LINK finwing_sweep)
  finwing_gtest(sweep_engine_test LABEL model LINK finwing_sweep)
  # The 4 x 4 App. D.2 subsample with the 30 s fixed horizon (minutes): one
  # process, not discovered.
  add_executable(sweep_steady_test test/sweep_steady_test.cc)
  target_link_libraries(sweep_steady_test PRIVATE finwing_sweep finwing_flags
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(sweep_steady_test PRIVATE
    FINWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    $<$<BOOL:${FINWING_SANITIZE}>:FINWING_SANITIZE=1>)
  set_target_properties(sweep_steady_test PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME sweep_steady_test COMMAND sweep_steady_test)
  set_tests_properties(sweep_steady_test PROPERTIES LABELS slow TIMEOUT 1500
    COST 1000)
endif()
