# libFuzzer targets, one per parser of user input (FINWING_FUZZ=ON, clang;
# the 'asan' preset). A target NAME is fuzz_NAME.cc here, with its seed
# corpus in corpus/NAME/ and optionally a dictionary NAME.dict; adding one is
# one finwing_fuzzer() line. tests/fuzz/run_fuzzers.sh fuzzes them all for a
# bounded time; each also runs over its seed corpus as a ctest, so a crash
# input saved into corpus/NAME/ stays a regression test.
function(finwing_fuzzer name)
  set(target fuzz_${name})
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE finwing finwing_flags ${ARGN})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  file(GLOB seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  if(NOT seeds)
    message(FATAL_ERROR "tests/fuzz/corpus/${name}/ has no seed inputs")
  endif()
  add_test(NAME fuzz.${name}.seed_corpus COMMAND ${target} ${seeds})
  set_tests_properties(fuzz.${name}.seed_corpus PROPERTIES LABELS unit)
endfunction()

finwing_fuzzer(config)
finwing_fuzzer(model_xml)
finwing_fuzzer(plugin_config)
finwing_fuzzer(gait)
finwing_fuzzer(morphology finwing_models)
finwing_fuzzer(cli_values)
finwing_fuzzer(experiment finwing_sweep)
finwing_fuzzer(mesh finwing_assets)
