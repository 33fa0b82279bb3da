# libfinwing_gait: pure gait descriptions (Sec. 3.2.7), the periodic
# waveforms of (2.6), the crank-rocker linkage and the input waveforms of
# Ch. 2. No MuJoCo: the gait servo plugin, the analytic model and the
# averaging analyses share these descriptions, not any physics. A shared
# library, so that libfinwing and the programs share one copy of its types.
add_library(finwing_gait SHARED
  waveform.cc
  gait.cc
  crank_rocker.cc
  input_waveforms.cc
)
add_library(finwing::gait ALIAS finwing_gait)
target_include_directories(finwing_gait PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/finwing>)
target_link_libraries(finwing_gait
  PUBLIC finwing_config
  PRIVATE finwing_flags)
set_target_properties(finwing_gait PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
