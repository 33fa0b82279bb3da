# finwing_assets: meshes for bodies, fins and wings (assimp import/export,
# generated fish bodies and NACA foils, foil geometry measured from meshes)
# and atomic output files.
find_package(assimp REQUIRED)

add_library(finwing_assets STATIC
  output_file.cc
  mesh.cc
  mesh_io.cc
  generate.cc
  measure.cc
)
target_include_directories(finwing_assets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(finwing_assets
  PUBLIC Eigen3::Eigen
  PRIVATE finwing_flags assimp::assimp)
