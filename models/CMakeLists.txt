# The bundled MJCF models are data; models/generator writes the fish and
# ornithopter models (MJCF text only: it needs the configuration and gait
# layers, not the plugins).
find_package(tomlplusplus REQUIRED)
add_library(finwing_models STATIC
  generator/mjcf_common.cc
  generator/morphology.cc
  generator/fish_generator.cc
  generator/planform.cc
  generator/ornithopter_generator.cc
)
target_include_directories(finwing_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(finwing_models
  PUBLIC finwing_config finwing_gait Eigen3::Eigen tomlplusplus::tomlplusplus
  PRIVATE finwing_flags)
