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
configure_file(version.h.in ${CMAKE_BINARY_DIR}/generated/runner/version.h)

add_library(finwing_runner STATIC
  cmd_validate.cc
  cmd_bench.cc
  cmd_model.cc
  cmd_run.cc
  cmd_phase_sweep.cc
  plot.cc
  cli_util.cc
  gait_run.cc
  io.cc
  paths.cc
  progress.cc
  provenance.cc
  run_output.cc
)
target_include_directories(finwing_runner PUBLIC
  ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(finwing_runner PRIVATE
  FINWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(finwing_runner
  PUBLIC finwing finwing_models CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE finwing_flags OpenSSL::Crypto)

add_executable(finwing_cli main.cc)
set_target_properties(finwing_cli PROPERTIES OUTPUT_NAME finwing)
target_link_libraries(finwing_cli PRIVATE finwing_runner finwing_flags)
