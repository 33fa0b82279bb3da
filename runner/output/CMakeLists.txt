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
  cli_keys.cc
  paths.cc
  plot.cc
  progress.cc
  provenance.cc
  validators.cc
)
target_include_directories(finwing_output PUBLIC
  ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
# The build's Python is compiled into the one file that looks for it, not
# into every unit: the others then compile to the same objects from any
# clone (ccache).
set_source_files_properties(paths.cc PROPERTIES
  COMPILE_DEFINITIONS "FINWING_PYTHON=\"${FINWING_PYTHON}\"")
target_link_libraries(finwing_output
  PUBLIC finwing finwing_assets nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE finwing_flags OpenSSL::Crypto)

# The plotting scripts the commands call, in share/finwing/plots next to the
# installed models (paths.h); the build tree gets the same layout as links.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/plots/
  DESTINATION share/finwing/plots FILES_MATCHING PATTERN "*.py")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/finwing)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/models
  ${CMAKE_BINARY_DIR}/share/finwing/models SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scripts/plots
  ${CMAKE_BINARY_DIR}/share/finwing/plots SYMBOLIC)

if(FINWING_BUILD_TESTS)
  finwing_gtest(validators_test LABEL unit LINK finwing_output)
endif()
