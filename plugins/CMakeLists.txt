# The pure layers first: configuration, gait descriptions (no MuJoCo).
add_subdirectory(config)
add_subdirectory(gait)

# libfinwing: finwing's MuJoCo engine plugins (one folder each, registering
# itself when the library loads), the plugin host and the force laws. Any
# MuJoCo program can load it (mj_loadPluginLibrary) or link it
# (find_package(finwing); target finwing::finwing). It links the pure
# layers' libraries (libfinwing_config, libfinwing_gait) beside it.
add_library(finwing SHARED
  laws/foil_laws.cc
  laws/downwash.cc
  laws/added_mass.cc
  laws/prescribed_motion.cc
  laws/buoyancy.cc
  laws/fluid_power.cc
  host/medium.cc
  host/registry.cc
  host/plugin_set.cc
  host/instance_handles.cc
  host/body_wrenches.cc
  host/accelerations.cc
  host/mujoco_errors.cc
  host/kinematics.cc
  host/named_body.cc
  host/actuated_joints.cc
  host/simulation.cc
  host/simulation_kinks.cc
  host/stages.cc
  host/diagnosis.cc
  medium/register.cc
  foil/foil_plugin.cc
  foil/foil_list.cc
  foil/register.cc
  downwash/downwash_plugin.cc
  downwash/register.cc
  added_mass/added_mass_plugin.cc
  added_mass/register.cc
  damper/damper_plugin.cc
  damper/register.cc
  buoyancy/buoyancy_plugin.cc
  buoyancy/register.cc
  foil_sensor/foil_sensor_plugin.cc
  foil_sensor/register.cc
  balance/balance_plugin.cc
  balance/register.cc
  gait_servo/gait_servo_plugin.cc
  gait_servo/register.cc
  vibration/vibration_plugin.cc
  vibration/register.cc
)
add_library(finwing::finwing ALIAS finwing)
target_include_directories(finwing PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/finwing>)
target_link_libraries(finwing
  PUBLIC finwing_gait finwing_config mujoco::mujoco Eigen3::Eigen
  PRIVATE finwing_flags Threads::Threads
    ${CMAKE_DL_LIBS})
set_target_properties(finwing PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# Calls inside the library bind to its own functions (no PLT, inlining
# across its symbols): nobody interposes finwing's functions, and a step
# makes dozens of such calls per evaluation.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  foreach(t finwing finwing_config finwing_gait)
    target_compile_options(${t} PRIVATE -fno-semantic-interposition)
  endforeach()
endif()
foreach(t finwing finwing_config finwing_gait)
  target_link_options(${t} PRIVATE -Wl,-Bsymbolic-functions)
endforeach()
