# finwing_config: strict key=value configuration (every key typed, with its
# unit and range; unknown keys rejected) and the shortest number text. Pure
# C++, no MuJoCo: the plugins, the model generators and the analytic model
# all read their settings through it. Compiled once, into libfinwing and
# into this static library.
add_library(finwing_config_objects OBJECT
  config.cc
  number_text.cc
)
target_include_directories(finwing_config_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(finwing_config_objects PRIVATE finwing_flags)
add_library(finwing_config STATIC)
target_link_libraries(finwing_config PUBLIC finwing_config_objects)
