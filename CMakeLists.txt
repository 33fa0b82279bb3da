cmake_minimum_required(VERSION 3.22)
project(finwing VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FINWING_BUILD_TESTS "Build the tests and benchmarks" ON)
option(FINWING_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FINWING_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(FINWING_MPI "Build the MPI sweep backend" ON)
# The Python package's extension (python/); not in the sanitizer and fuzz
# builds, whose libraries need a runtime the interpreter does not carry.
if(FINWING_SANITIZE OR FINWING_FUZZ)
  set(python_module_default OFF)
else()
  set(python_module_default ON)
endif()
option(FINWING_PYTHON_MODULE "Build the Python package's extension module"
  ${python_module_default})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FinwingOptions)
include(FinwingDependencies)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

if(FINWING_BUILD_TESTS)
  enable_testing()
  include(FinwingTesting)
endif()

# Each layer uses only the ones above it here (docs/architecture.md).
add_subdirectory(plugins)
add_subdirectory(models)
add_subdirectory(assets)
add_subdirectory(render)
add_subdirectory(runner)
if(FINWING_PYTHON_MODULE)
  add_subdirectory(python)
endif()

if(FINWING_BUILD_TESTS)
  add_subdirectory(tests)
endif()

include(FinwingInstall)
