# finwing_tunnel: wind-tunnel sweeps of the ornithopter, the linear model
# (5.1) and trim (`finwing trim`: trim_answer.h), on the grid runner of
# runner/sweep.
add_library(finwing_tunnel STATIC
  tunnel_model.cc
  tunnel_run.cc
  linear_model.cc
  trim.cc
  tunnel_sweep.cc
  trim_answer.cc
)
target_link_libraries(finwing_tunnel
  PUBLIC finwing_sweep finwing_optimize
  PRIVATE finwing_flags)

if(FINWING_BUILD_TESTS)
  finwing_gtest(tunnel_test LABEL model LINK finwing_tunnel
    DEFINES FINWING_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  finwing_gtest(ornithopter_test LABEL model LINK finwing_tunnel)
endif()
