# finwing_gtest(NAME LABEL <unit|model|cli|slow> LINK <libraries>...
#               [DEFINES <definitions>...])
# One GoogleTest program NAME from test/NAME.cc (or NAME.cc) of the calling
# folder, linked with
# the library it tests and nothing else, its tests discovered one ctest each
# under LABEL (ctest -L unit is the quick loop). The tests find the bundled
# models through FINWING_MODELS.
find_package(GTest REQUIRED)
include(GoogleTest)

function(finwing_gtest name)
  cmake_parse_arguments(T "" "LABEL" "LINK;DEFINES" ${ARGN})
  if(NOT T_LABEL MATCHES "^(unit|model|cli|slow)$")
    message(FATAL_ERROR "finwing_gtest(${name}): LABEL unit|model|cli|slow")
  endif()
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/test/${name}.cc)
  if(NOT EXISTS ${source})
    set(source ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  endif()
  add_executable(${name} ${source})
  target_compile_definitions(${name} PRIVATE ${T_DEFINES})
  target_link_libraries(${name} PRIVATE ${T_LINK} finwing_flags
    GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${T_LABEL}
      ENVIRONMENT "FINWING_MODELS=${PROJECT_SOURCE_DIR}/models")
endfunction()
