# The finwing program: one file per subcommand, each parsing its options and
# calling one library function.
find_package(NLopt CONFIG REQUIRED)
add_executable(finwing_cli
  main.cc
  cmd_accuracy.cc
  cmd_assets.cc
  cmd_attach.cc
  cmd_averaging.cc
  cmd_bench.cc
  cmd_cart_fin.cc
  cmd_compare.cc
  cmd_keys.cc
  cmd_merge.cc
  cmd_model.cc
  cmd_optimize.cc
  cmd_phase_sweep.cc
  cmd_plot.cc
  cmd_render.cc
  cmd_run.cc
  cmd_sweep.cc
  cmd_trim.cc
  cmd_tunnel.cc
  cmd_validate.cc
  cmd_waveform.cc
)
set_target_properties(finwing_cli PROPERTIES OUTPUT_NAME finwing)
target_link_libraries(finwing_cli PRIVATE
  finwing_run finwing_compare finwing_averaging finwing_sweep
  finwing_optimize finwing_tunnel finwing_attach finwing_requests finwing_render finwing_assets
  finwing_models finwing_model_files CLI11::CLI11 NLopt::nlopt finwing_flags)
