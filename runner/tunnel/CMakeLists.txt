# Wind-tunnel sweeps of the ornithopter, the linear model (5.1) and trim
# on the grid runner of runner/sweep.
add_library(finwing_tunnel STATIC
  mjcf_text.cc
  tunnel_model.cc
  tunnel_run.cc
  linear_model.cc
  trim.cc
  tunnel_sweep.cc
  cmd_tunnel.cc
  cmd_trim.cc
)
target_link_libraries(finwing_tunnel
  PUBLIC finwing_sweep finwing_runner
  PRIVATE finwing_flags)
