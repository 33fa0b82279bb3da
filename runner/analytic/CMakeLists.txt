# finwing_analytic: the independent analytic model of the multi-link fish
# (Sec. 3.2, App. B.1). Its own formulas: it shares the morphology and the
# pure gait description with the plugin model, no physics and no plugin code.
find_package(Boost 1.74 REQUIRED)
add_library(finwing_analytic STATIC
  chain.cc
  dynamics.cc
  appendix_b1.cc
  group_dynamics.cc
  analytic_run.cc
)
target_include_directories(finwing_analytic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(finwing_analytic
  PUBLIC finwing_models finwing_gait Eigen3::Eigen Boost::headers
  PRIVATE finwing_flags)

if(FINWING_BUILD_TESTS)
  finwing_gtest(analytic_model_test LABEL unit LINK finwing_analytic)
endif()
