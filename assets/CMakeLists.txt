# finwing_assets: meshes for bodies, fins and wings (assimp import/export,
# generated fish bodies and NACA foils, foil geometry measured from meshes),
# atomic output files and the actions of `finwing assets` (actions.h).
find_package(assimp REQUIRED)

add_library(finwing_assets STATIC
  output_file.cc
  interrupt.cc
  mesh.cc
  mesh_io.cc
  generate.cc
  measure.cc
  actions.cc
)
target_include_directories(finwing_assets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(finwing_assets
  PUBLIC Eigen3::Eigen
  PRIVATE finwing_flags assimp::assimp nlohmann_json::nlohmann_json)

if(FINWING_BUILD_TESTS)
  finwing_gtest(assets_actions_test LABEL unit
    LINK finwing_assets nlohmann_json::nlohmann_json)
endif()
