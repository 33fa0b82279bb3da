find_package(Git QUIET)
set(FINWING_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE FINWING_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET)
  if(NOT FINWING_GIT_REVISION)
    set(FINWING_GIT_REVISION "unknown")
  endif()
endif()
add_subdirectory(analytic)

configure_file(version.h.in ${CMAKE_BINARY_DIR}/generated/runner/version.h)

add_library(finwing_runner STATIC
  cmd_validate.cc
  bare_model.cc
  cmd_bench.cc
  cmd_model.cc
  cmd_model_ornithopter.cc
  cmd_run.cc
  cmd_compare.cc
  compare.cc
  cmd_phase_sweep.cc
  plot.cc
  cmd_render.cc
  cmd_assets.cc
  cli_util.cc
  gait_run.cc
  io.cc
  paths.cc
  progress.cc
  provenance.cc
  run_output.cc
  averaging_json.cc
  cmd_waveform.cc
  cmd_averaging.cc
  cmd_cart_fin.cc
)
target_include_directories(finwing_runner PUBLIC
  ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
# The source folder is compiled into the two files that look there, not into
# every unit: the others then compile to the same objects from any clone
# (ccache).
set_source_files_properties(paths.cc plot.cc PROPERTIES
  COMPILE_DEFINITIONS "FINWING_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";FINWING_PYTHON=\"${FINWING_PYTHON}\"")
target_link_libraries(finwing_runner
  PUBLIC finwing finwing_models finwing_render finwing_assets finwing_analytic
    finwing_averaging CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE finwing_flags OpenSSL::Crypto)

add_subdirectory(sweep)
add_subdirectory(tunnel)

add_executable(finwing_cli main.cc)
set_target_properties(finwing_cli PROPERTIES OUTPUT_NAME finwing)
target_link_libraries(finwing_cli PRIVATE finwing_runner finwing_sweep
  finwing_tunnel finwing_flags)

# The plotting scripts the subcommands call (runner/plot.cc looks in
# share/finwing/plots next to the installed models).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/plots/
  DESTINATION share/finwing/plots FILES_MATCHING PATTERN "*.py")
