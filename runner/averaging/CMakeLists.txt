# finwing_averaging: input waveforms' shape parameters and costs, waveform
# optimization (NLopt), numerical symmetric products and averaged dynamics
# (Ch. 2, Sec. 1.2, Sec. 3.2.3.5), the runs that check them in MuJoCo, and
# the studies of the waveform, averaging and cart-fin commands.
find_package(NLopt CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED)
add_library(finwing_averaging STATIC
  period_quadrature.cc
  shape_parameters.cc
  input_costs.cc
  waveform_optimizer.cc
  symmetric_product.cc
  mujoco_system.cc
  run_record.cc
  cart_fin.cc
  cart_fin_run.cc
  vibration_run.cc
  averaging_json.cc
  study_text.cc
  solution_family.cc
  averaging_study.cc
  averaging_study_runs.cc
  waveform_study.cc
  cart_fin_study.cc
)
target_include_directories(finwing_averaging PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(finwing_averaging
  PUBLIC finwing finwing_gait finwing_output Eigen3::Eigen
  PRIVATE finwing_flags NLopt::nlopt Boost::headers)

if(FINWING_BUILD_TESTS)
  foreach(name averaging_waveform_test averaging_optimizer_test
      averaging_solution_family_test)
    finwing_gtest(${name} LABEL unit LINK finwing_averaging)
  endforeach()
  foreach(name averaging_symmetric_test averaging_vibration_test
      averaging_cart_fin_test)
    finwing_gtest(${name} LABEL model LINK finwing_averaging)
  endforeach()
endif()
