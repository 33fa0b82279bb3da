# finwing_output: what every command's results need: atomic files and
# output folders, provenance, progress with ETA, the plots (Python scripts)
# and where the bundled models and scripts are (build tree or install).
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
configure_file(version.h.in ${CMAKE_BINARY_DIR}/generated/runner/output/version.h)

add_library(finwing_output STATIC
  paths.cc
  plot.cc
  progress.cc
  provenance.cc
  validators.cc
)
target_include_directories(finwing_output PUBLIC
  ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
# The source folder is compiled into the two files that look there, not into
# every unit: the others then compile to the same objects from any clone
# (ccache).
set_source_files_properties(paths.cc plot.cc PROPERTIES
  COMPILE_DEFINITIONS "FINWING_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";FINWING_PYTHON=\"${FINWING_PYTHON}\"")
target_link_libraries(finwing_output
  PUBLIC finwing finwing_assets nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE finwing_flags OpenSSL::Crypto)

# The plotting scripts the commands call (plot.cc looks in share/finwing/plots
# next to the installed models).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/plots/
  DESTINATION share/finwing/plots FILES_MATCHING PATTERN "*.py")
