# finwing_run: one gait run of a model (period means, impulses, costs, the
# time series) and its outputs; `finwing run`, `validate`, `phase-sweep`;
# the same tree without plugins and the bench against it.
add_library(finwing_run STATIC
  gait_run.cc
  timestep_policy.cc
  run_output.cc
  bare_model.cc
  model_run.cc
  model_description.cc
  phase_sweep.cc
  bench.cc
)
target_link_libraries(finwing_run
  PUBLIC finwing finwing_gait finwing_models finwing_output
  PRIVATE finwing_flags)

if(FINWING_BUILD_TESTS)
  finwing_gtest(fish_test LABEL model LINK finwing_run)
  finwing_gtest(foil_sensor_series_test LABEL model LINK finwing_run)
  finwing_gtest(timestep_policy_test LABEL model LINK finwing_run)
  finwing_gtest(foil_heave_pitch_test LABEL model LINK finwing_run
    DEFINES FINWING_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  finwing_gtest(phase_sweep_test LABEL model LINK finwing_run
    DEFINES FINWING_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()
