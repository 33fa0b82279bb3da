# The plugins, the models, rendering and assets, and the finwing program
# (each runner/<domain>/ registers its own tests). Labels: unit (one
# library's functions, seconds), model (simulations of models), cli (the
# program), slow (minutes).
set(models_dir FINWING_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# Force laws and the plugin host.
foreach(name laws_foil_test laws_downwash_test laws_added_mass_test
    laws_prescribed_motion_test laws_buoyancy_test laws_fluid_power_test
    body_wrenches_test)
  finwing_gtest(${name} LABEL unit LINK finwing)
endforeach()
finwing_gtest(crank_rocker_test LABEL unit LINK finwing_gait)
finwing_gtest(request_keys_test LABEL unit LINK finwing_config)
finwing_gtest(mjcf_common_test LABEL unit LINK finwing_models)
foreach(name foil_model_test buoyancy_model_test host_bad_input_test
    host_threads_test
    host_numerical_safety_test stepper_test kink_steps_test)
  finwing_gtest(${name} LABEL model LINK finwing)
endforeach()
finwing_gtest(fuzz_findings_test LABEL model
  LINK finwing finwing_models finwing_assets)
# Plain mj_step on finwing's engine plugins against the hooked stepper, the
# models of added mass and downwash, and the pipeline stages skipped at load.
foreach(name added_mass_model_test downwash_model_test plain_step_test
    host_stages_test foil_sensor_model_test)
  finwing_gtest(${name} LABEL model LINK finwing DEFINES ${models_dir})
endforeach()
finwing_gtest(cli_test LABEL cli LINK finwing_output
  DEFINES ${models_dir} FINWING_BIN="$<TARGET_FILE:finwing_cli>")
add_dependencies(cli_test finwing_cli)
# finwing optimize on small real sweeps (turn-rate contours, not_steady runs).
finwing_gtest(optimize_cli_test LABEL cli
  DEFINES FINWING_BIN="$<TARGET_FILE:finwing_cli>")
target_link_libraries(optimize_cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(optimize_cli_test finwing_cli)

add_test(NAME BundledModelsAreGenerated
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bundled_models_test.sh
          $<TARGET_FILE:finwing_cli> ${PROJECT_SOURCE_DIR})

# The Python tests (pytest, in the pinned .venv), one process per file: the
# wheel's own bindings with the plugin library loaded by path, strict XML of
# every model, and the package finwing (make python installs it), which
# loads its own copy of the library. Not in the sanitizer build: its
# libfinwing needs the sanitizer runtime, which the Python interpreter does
# not carry; the C++ tests run the same plugin code under the sanitizers.
if(NOT FINWING_SANITIZE)
  foreach(name mujoco_bindings mjcf_well_formed foil_sensor attach_swimmers
      package tuna_env catalogue request_keys number_types interrupts state
      saved_xml)
    add_test(NAME python.${name}
      COMMAND ${FINWING_PYTHON} -m pytest -q -p no:cacheprovider
        ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(python.${name} PROPERTIES
      ENVIRONMENT "FINWING=$<TARGET_FILE:finwing_cli>" COST 200 LABELS slow)
  endforeach()
endif()

# Every bench case runs: each bundled model, plugins and sensors included,
# compiles bare too (runner/run/bare_model.h).
add_test(NAME bench_cli_runs_every_case
  COMMAND finwing_cli bench --steps 200 --repeats 1)
set_tests_properties(bench_cli_runs_every_case PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "three-foils.*tuna-hydro.*tuna-servo.*appendix-40hz.*tuna-run")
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
# The command line of the sweeps: one process (not discovered), the tests
# share one reference sweep.
add_executable(sweep_cli_test sweep_cli_test.cc)
target_link_libraries(sweep_cli_test PRIVATE finwing_flags GTest::gtest
  GTest::gtest_main)
target_include_directories(sweep_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sweep_cli_test PRIVATE
  FINWING_BIN="$<TARGET_FILE:finwing_cli>"
  FINWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(sweep_cli_test PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME sweep_cli_test COMMAND sweep_cli_test)
add_dependencies(sweep_cli_test finwing_cli)
# The longest tests first (ctest -j starts them by COST; a clean build folder
# has no timings of its own), so that the short ones fill the other core.
set_tests_properties(sweep_cli_test PROPERTIES TIMEOUT 1200 COST 1000
  LABELS slow)

# Off-screen rendering (OSMesa) and assets.
foreach(name render_image_test render_montage_test render_video_test
    render_resume_test)
  finwing_gtest(${name} LABEL model LINK finwing_render
    DEFINES FINWING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()
# MuJoCo loads the meshes the assets write.
finwing_gtest(assets_test LABEL unit LINK finwing_assets mujoco::mujoco)

# The program: rendering and assets, the tunnel.
finwing_gtest(render_assets_cli_test LABEL cli LINK nlohmann_json::nlohmann_json
  DEFINES FINWING_CLI="$<TARGET_FILE:finwing_cli>" ${models_dir})
add_dependencies(render_assets_cli_test finwing_cli)
finwing_gtest(tunnel_cli_test LABEL cli
  DEFINES FINWING_BIN="$<TARGET_FILE:finwing_cli>" ${models_dir})
add_dependencies(tunnel_cli_test finwing_cli)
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
set_tests_properties(bad_inputs.catalogue PROPERTIES COST 500 LABELS slow)
set_tests_properties(bad_inputs.good_model_validates PROPERTIES LABELS cli)

# The key tables of docs/ are the ones the program declares
# (scripts/check_key_tables.py; --update rewrites them).
add_test(NAME docs.key_tables
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_key_tables.py
    $<TARGET_FILE:finwing_cli> ${PROJECT_SOURCE_DIR}/docs)
set_tests_properties(docs.key_tables PROPERTIES LABELS cli)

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
  set_tests_properties(determinism.${name} PROPERTIES COST 600 LABELS slow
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
set_tests_properties(BundledModelsAreGenerated compare_cli_writes_outputs
  compare_cli_rejects_unknown_fish InstallAndFindPackage
  determinism.checker.threads_pass determinism.checker.resume_pass
  determinism.checker.catches_completion_order
  determinism.checker.catches_duplicates_on_resume PROPERTIES LABELS cli)

# The layering of the includes (scripts/check_layering.py, also in make
# lint), and the check's own test: a tree with three includes against it
# and a helper header in the command line.
add_test(NAME layering.source_tree
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
    ${PROJECT_SOURCE_DIR})
add_test(NAME layering.catches_upward_includes
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
    ${CMAKE_CURRENT_SOURCE_DIR}/layering/upward)
set_tests_properties(layering.catches_upward_includes PROPERTIES
  PASS_REGULAR_EXPRESSION "4 findings against the layers")
set_tests_properties(layering.source_tree layering.catches_upward_includes
  PROPERTIES LABELS unit)
