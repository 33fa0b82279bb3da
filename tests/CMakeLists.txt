find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area; each test file is small and self-contained.
function(finwing_test name)
  add_executable(${name} ${name}.cc ${ARGN})
  target_link_libraries(${name} PRIVATE finwing finwing_flags
    GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "FINWING_MODELS=${PROJECT_SOURCE_DIR}/models")
endfunction()

finwing_test(laws_foil_test)
finwing_test(laws_downwash_test)
finwing_test(foil_model_test)
finwing_test(host_bad_input_test)
finwing_test(host_threads_test)

add_executable(host_callback_test host_callback_test.cc)
target_link_libraries(host_callback_test PRIVATE finwing finwing_flags
  GTest::gtest)
target_include_directories(host_callback_test PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(host_callback_test PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(host_callback_test DISCOVERY_TIMEOUT 60)

# The analytic model and its comparison with the plugin model (issue 5).
foreach(t analytic_mass_matrix_test analytic_model_test
    analytic_acceleration_test analytic_compare_test)
  finwing_test(${t})
  target_link_libraries(${t} PRIVATE finwing_runner finwing_analytic)
endforeach()
add_test(NAME compare_cli_writes_outputs
  COMMAND finwing_cli compare text --duration 2 --average-from 1
    --reference mujoco-ellipsoid --out ${CMAKE_BINARY_DIR}/compare_cli_test)
set_tests_properties(compare_cli_writes_outputs PROPERTIES
  PASS_REGULAR_EXPRESSION "agree: .*wrote .*compare.json, trajectories.csv")
add_test(NAME compare_cli_rejects_unknown_fish
  COMMAND finwing_cli compare no_such_fish)
set_tests_properties(compare_cli_rejects_unknown_fish PROPERTIES
  PASS_REGULAR_EXPRESSION "MODEL_OR_MORPHOLOGY 'no_such_fish': expected an MJCF file")
