# libfinwing: the plugin host, the force laws and the plugins. Any MuJoCo
# program can link it (find_package(finwing); target finwing::finwing).
add_library(finwing SHARED
  laws/foil_laws.cc
  laws/downwash.cc
  laws/added_mass.cc
  host/config.cc
  host/medium.cc
  host/registry.cc
  host/plugin_set.cc
  host/dispatch.cc
  host/kinematics.cc
  host/motor_joints.cc
  host/simulation.cc
  host/diagnosis.cc
  foil/foil_plugin.cc
  downwash/downwash_plugin.cc
  added_mass/added_mass_plugin.cc
  damper/damper_plugin.cc
  balance/balance_plugin.cc
  gait/waveform.cc
  gait/gait.cc
  gait/crank_rocker.cc
  gait/gait_servo_plugin.cc
  gait/input_waveforms.cc
  vibration/vibration_plugin.cc
  register_builtin.cc
)
add_library(finwing::finwing ALIAS finwing)
target_include_directories(finwing PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/finwing>)
target_link_libraries(finwing
  PUBLIC mujoco::mujoco Eigen3::Eigen
  PRIVATE finwing_flags Threads::Threads)
set_target_properties(finwing PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

add_subdirectory(averaging)
