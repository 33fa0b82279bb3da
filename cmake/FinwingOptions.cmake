# Compiler flags shared by every finwing target.
add_library(finwing_flags INTERFACE)
target_compile_options(finwing_flags INTERFACE -Wall -Wextra -Wpedantic)
# MuJoCo's x86-64 binaries (the wheel, the release archives) are built for
# AVX and run only where it is. finwing, built for the same instruction set,
# steps with about 300 fewer instructions per evaluation (the VEX forms take
# three operands). AVX adds no fused multiply-add: the arithmetic is the same.
option(FINWING_AVX "Compile for AVX on x86-64, as MuJoCo's binaries are" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx FINWING_COMPILER_HAS_MAVX)
if(FINWING_AVX AND FINWING_COMPILER_HAS_MAVX AND
   CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_compile_options(finwing_flags INTERFACE -mavx)
endif()
if(FINWING_SANITIZE)
  target_compile_options(finwing_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(finwing_flags INTERFACE -fsanitize=address,undefined)
endif()
# libFuzzer needs clang. The libraries (the parsers the fuzz targets call)
# are built with its coverage instrumentation, the programs and tests without
# (it only slows them down); only the fuzz targets link libFuzzer's main.
if(FINWING_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FINWING_FUZZ needs clang (e.g. the 'asan' preset: "
      "cmake --preset asan)")
  endif()
  target_compile_options(finwing_flags INTERFACE
    $<$<NOT:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>>:-fsanitize=fuzzer-no-link>)
endif()
# ccache (scripts/install-deps.sh installs it): a clean clone (CI) compiles
# only the units that changed since a build anywhere on this machine. Paths
# under the source folder are rewritten relative (CCACHE_BASEDIR) and the
# build folder is left out of the hash, so clones in other folders hit too.
option(FINWING_CCACHE "Compile through ccache when it is installed" ON)
find_program(FINWING_CCACHE_PROGRAM ccache)
if(FINWING_CCACHE AND FINWING_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
    CCACHE_NOHASHDIR=1 ${FINWING_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
endif()
