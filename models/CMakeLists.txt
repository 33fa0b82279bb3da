# The bundled MJCF models are data. models/generator writes the fish and
# ornithopter MJCF text from the configuration and gait layers alone;
# models/files writes the files of `finwing model`, checked by loading them
# with the plugins, a fish's with its meshes.
find_package(tomlplusplus REQUIRED)
add_library(finwing_models STATIC
  generator/mjcf_common.cc
  generator/morphology.cc
  generator/morphology_presets.cc
  generator/fish_generator.cc
  generator/planform.cc
  generator/ornithopter_generator.cc
  generator/ornithopter_validate.cc
)
target_include_directories(finwing_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(finwing_models
  PUBLIC finwing_config finwing_gait Eigen3::Eigen tomlplusplus::tomlplusplus
  PRIVATE finwing_flags)

add_subdirectory(files)
