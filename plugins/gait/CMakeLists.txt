# finwing_gait: pure gait descriptions (Sec. 3.2.7), the periodic waveforms
# of (2.6), the crank-rocker linkage and the input waveforms of Ch. 2. No
# MuJoCo: the gait servo plugin, the analytic model and the averaging
# analyses share these descriptions, not any physics. Compiled once, into
# libfinwing and into this static library.
add_library(finwing_gait_objects OBJECT
  waveform.cc
  gait.cc
  crank_rocker.cc
  input_waveforms.cc
)
target_include_directories(finwing_gait_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(finwing_gait_objects PRIVATE finwing_flags)
add_library(finwing_gait STATIC)
target_link_libraries(finwing_gait PUBLIC finwing_gait_objects finwing_config)
