# finwing_attach: finwing's fluid forces added to any MJCF model (`finwing
# attach`): foils measured from the bodies' geoms, the medium, the gait
# servo, the downwash, the added mass and buoyancy.
find_package(tomlplusplus REQUIRED)
find_package(tinyxml2 REQUIRED)

add_library(finwing_attach STATIC
  attach_spec.cc
  geometry.cc
  model_measure.cc
  spec_edit.cc
  attach.cc
)
target_link_libraries(finwing_attach
  PUBLIC finwing finwing_assets tomlplusplus::tomlplusplus Eigen3::Eigen
  PRIVATE finwing_flags tinyxml2::tinyxml2)

if(FINWING_BUILD_TESTS)
  finwing_gtest(attach_test LABEL unit LINK finwing_attach
    DEFINES FINWING_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()
