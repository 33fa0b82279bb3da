find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area; each test file is small and self-contained.
function(finwing_test name)
  add_executable(${name} ${name}.cc ${ARGN})
  target_link_libraries(${name} PRIVATE finwing finwing_runner finwing_flags
    GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "FINWING_MODELS=${PROJECT_SOURCE_DIR}/models")
endfunction()

# Paths are compiled only into the tests that use them, so that the others
# compile to the same objects from any clone (ccache).
set_source_files_properties(tunnel_test.cc added_mass_model_test.cc plain_step_test.cc
  cli_test.cc foil_heave_pitch_test.cc downwash_model_test.cc PROPERTIES
  COMPILE_DEFINITIONS FINWING_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

finwing_test(laws_foil_test)
finwing_test(laws_downwash_test)
finwing_test(laws_added_mass_test)
finwing_test(foil_model_test)
finwing_test(host_bad_input_test)
finwing_test(host_threads_test)
finwing_test(host_numerical_safety_test)
finwing_test(fuzz_findings_test)
finwing_test(added_mass_model_test)
finwing_test(downwash_model_test)
finwing_test(stepper_test)
finwing_test(fish_test)
finwing_test(mjcf_common_test)
finwing_test(foil_heave_pitch_test)
finwing_test(cli_test)
target_compile_definitions(cli_test PRIVATE FINWING_BIN="$<TARGET_FILE:finwing_cli>")
add_dependencies(cli_test finwing_cli)

add_test(NAME BundledModelsAreGenerated
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bundled_models_test.sh
          $<TARGET_FILE:finwing_cli> ${PROJECT_SOURCE_DIR})

# Plain mj_step on finwing's engine plugins against the hooked stepper, the
# law of prescribed motion, and the plugins' wrenches against mj_applyFT.
finwing_test(plain_step_test)
finwing_test(laws_prescribed_motion_test)
finwing_test(body_wrenches_test)

# finwing's plugins in the wheel's own Python bindings, and strict XML of
# every shipped and generated model (pytest, in the pinned .venv). Not in the
# sanitizer build: its libfinwing needs the sanitizer runtime, which the
# Python interpreter does not carry; the C++ tests run the same plugin code
# under the sanitizers.
if(NOT FINWING_SANITIZE)
  add_test(NAME python.pytest
    COMMAND ${FINWING_PYTHON} -m pytest -q -p no:cacheprovider
      ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "FINWING=$<TARGET_FILE:finwing_cli>" COST 200)
endif()

# The analytic model and its comparison with the plugin model.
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
add_test(NAME InstallAndFindPackage
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER}
          "$<$<BOOL:${FINWING_SANITIZE}>:-fsanitize=address,undefined>")
# Gait sweeps and optimization.
foreach(name sweep_axis_test sweep_engine_test sweep_optimize_test)
  finwing_test(${name})
  target_link_libraries(${name} PRIVATE finwing_sweep)
endforeach()
# One process each (not discovered): the CLI tests share one reference sweep;
# the steady-state test runs the 4 x 4 App. D.2 subsample with the 30 s
# fixed horizon (minutes).
foreach(name sweep_cli_test sweep_steady_test)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE finwing_sweep finwing_flags
    GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FINWING_BIN="$<TARGET_FILE:finwing_cli>"
    FINWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
endforeach()
add_dependencies(sweep_cli_test finwing_cli)
set_tests_properties(sweep_cli_test PROPERTIES TIMEOUT 1200)
set_tests_properties(sweep_steady_test PROPERTIES TIMEOUT 1500)
# The longest tests first (ctest -j starts them by COST; a clean build folder
# has no timings of its own), so that the short ones fill the other core.
set_tests_properties(sweep_cli_test sweep_steady_test PROPERTIES COST 1000)
# The two model studies that run fewer cases under the sanitizers.
if(FINWING_SANITIZE)
  target_compile_definitions(analytic_compare_test PRIVATE FINWING_SANITIZE=1)
  target_compile_definitions(sweep_steady_test PRIVATE FINWING_SANITIZE=1)
endif()

# Off-screen rendering (OSMesa) and assets.
foreach(name render_image_test render_montage_test render_video_test
    render_resume_test)
  finwing_test(${name})
  target_link_libraries(${name} PRIVATE finwing_render)
endforeach()
target_compile_definitions(render_image_test PRIVATE
  FINWING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

finwing_test(assets_test)
target_link_libraries(assets_test PRIVATE finwing_assets)

add_executable(render_assets_cli_test render_assets_cli_test.cc)
target_include_directories(render_assets_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(render_assets_cli_test PRIVATE GTest::gtest GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(render_assets_cli_test PRIVATE
  FINWING_CLI="$<TARGET_FILE:finwing_cli>"
  FINWING_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_dependencies(render_assets_cli_test finwing_cli)
set_target_properties(render_assets_cli_test PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(render_assets_cli_test DISCOVERY_TIMEOUT 60)
# Input waveforms, symmetric products and averaging (Ch. 2, Sec. 3.2.3.5).
finwing_test(averaging_waveform_test)
target_link_libraries(averaging_waveform_test PRIVATE finwing_averaging)
finwing_test(averaging_optimizer_test)
target_link_libraries(averaging_optimizer_test PRIVATE finwing_averaging)
finwing_test(averaging_symmetric_test)
target_link_libraries(averaging_symmetric_test PRIVATE finwing_averaging)
finwing_test(averaging_vibration_test)
target_link_libraries(averaging_vibration_test PRIVATE finwing_averaging)
finwing_test(averaging_cart_fin_test)
target_link_libraries(averaging_cart_fin_test PRIVATE finwing_averaging)
# The ornithopter in the wind tunnel.
finwing_test(crank_rocker_test)
foreach(name ornithopter_test tunnel_test)
  finwing_test(${name})
  target_link_libraries(${name} PRIVATE finwing_tunnel)
endforeach()
add_executable(tunnel_cli_test tunnel_cli_test.cc)
target_link_libraries(tunnel_cli_test PRIVATE finwing_flags GTest::gtest
  GTest::gtest_main)
target_include_directories(tunnel_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tunnel_cli_test PRIVATE
  FINWING_BIN="$<TARGET_FILE:finwing_cli>"
  FINWING_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
set_target_properties(tunnel_cli_test PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(tunnel_cli_test finwing_cli)
add_test(NAME tunnel_cli_test COMMAND tunnel_cli_test)
if(FINWING_FUZZ)
  add_subdirectory(fuzz)
endif()

# Debian's python3 (scripts/install-deps.sh installs it) before any on PATH:
# a version manager's shim can take seconds to start each time.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The bad-input catalogue (tests/bad_inputs/run_catalogue.py): every
# subcommand over every case; and the model the cases are broken copies of.
add_test(NAME bad_inputs.catalogue
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_catalogue.py
    --finwing $<TARGET_FILE:finwing_cli>)
add_test(NAME bad_inputs.good_model_validates
  COMMAND finwing_cli validate ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/good/two_foils.xml)
set_tests_properties(bad_inputs.catalogue bad_inputs.good_model_validates
  PROPERTIES ENVIRONMENT "FINWING_MODELS=${PROJECT_SOURCE_DIR}/models")
set_tests_properties(bad_inputs.catalogue PROPERTIES COST 500)

# Determinism and resume (tests/determinism): one ctest per line of
# commands.txt; and the checker's own tests on a small resumable job, which
# it must pass and whose two deliberate bugs it must catch.
set(determinism ${CMAKE_CURRENT_SOURCE_DIR}/determinism)
file(STRINGS ${determinism}/commands.txt determinism_lines REGEX "^[^#]")
foreach(line IN LISTS determinism_lines)
  if(NOT line MATCHES "^([A-Za-z0-9_.-]+): (.+)$")
    message(FATAL_ERROR "tests/determinism/commands.txt: bad line '${line}'")
  endif()
  set(name ${CMAKE_MATCH_1})
  string(REPLACE "{source}" "${PROJECT_SOURCE_DIR}" check "${CMAKE_MATCH_2}")
  string(REPLACE "{finwing}" "$<TARGET_FILE:finwing_cli>" check "${check}")
  separate_arguments(check UNIX_COMMAND "${check}")
  add_test(NAME determinism.${name}
    COMMAND Python3::Interpreter ${determinism}/check_command.py ${check})
  set_tests_properties(determinism.${name} PROPERTIES COST 600
    ENVIRONMENT "FINWING_MODELS=${PROJECT_SOURCE_DIR}/models")
endforeach()
set(writer ${Python3_EXECUTABLE} ${determinism}/resumable_writer.py
  --out {out} --threads {threads})
add_test(NAME determinism.checker.threads_pass
  COMMAND Python3::Interpreter ${determinism}/check_command.py threads -- ${writer})
add_test(NAME determinism.checker.resume_pass
  COMMAND Python3::Interpreter ${determinism}/check_command.py resume
    --kill-when points.csv:25 -- ${writer})
add_test(NAME determinism.checker.catches_completion_order
  COMMAND Python3::Interpreter ${determinism}/check_command.py threads --
    ${writer} --bug completion-order)
add_test(NAME determinism.checker.catches_duplicates_on_resume
  COMMAND Python3::Interpreter ${determinism}/check_command.py resume
    --kill-when points.csv:25 -- ${writer} --bug restart)
set_tests_properties(determinism.checker.catches_completion_order PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL: points.csv: 1-thread and 2-thread differ")
set_tests_properties(determinism.checker.catches_duplicates_on_resume
  PROPERTIES PASS_REGULAR_EXPRESSION
  "FAIL: points.csv: uninterrupted and killed-and-resumed differ")
