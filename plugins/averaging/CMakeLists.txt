# libfinwing_averaging: input waveforms' shape parameters and costs, waveform
# optimization (NLopt), numerical symmetric products and averaged dynamics
# (Ch. 2, Sec. 1.2, Sec. 3.2.3.5).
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
)
target_include_directories(finwing_averaging PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(finwing_averaging
  PUBLIC finwing Eigen3::Eigen
  PRIVATE finwing_flags NLopt::nlopt Boost::headers)
