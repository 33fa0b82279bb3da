# libfinwing_config: strict key=value configuration (every key typed, with
# its unit and range; unknown keys rejected) and the shortest number text.
# Pure C++, no MuJoCo: the plugins, the model generators and the analytic
# model all read their settings through it. A shared library, so that every
# program and libfinwing share one copy (one ConfigError type).
add_library(finwing_config SHARED
  config.cc
  number_text.cc
  request_keys.cc
)
add_library(finwing::config ALIAS finwing_config)
target_include_directories(finwing_config PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/finwing>)
target_link_libraries(finwing_config PRIVATE finwing_flags)
set_target_properties(finwing_config PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
