# finwing_model_files: the model files `finwing model` writes (MJCF from
# models/generator, loaded with the plugins to check it; a fish's meshes).
add_library(finwing_model_files STATIC
  fish_model_file.cc
  ornithopter_model_file.cc
)
target_link_libraries(finwing_model_files
  PUBLIC finwing_models
  PRIVATE finwing finwing_assets finwing_flags)

if(FINWING_BUILD_TESTS)
  finwing_gtest(model_file_test LABEL model LINK finwing_model_files)
endif()
