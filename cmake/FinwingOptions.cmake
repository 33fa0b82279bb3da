# Compiler flags shared by every finwing target.
add_library(finwing_flags INTERFACE)
target_compile_options(finwing_flags INTERFACE -Wall -Wextra -Wpedantic)
if(FINWING_SANITIZE)
  target_compile_options(finwing_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(finwing_flags INTERFACE -fsanitize=address,undefined)
endif()
# libFuzzer needs clang. The library and every program are built with its
# coverage instrumentation; only the fuzz targets link libFuzzer's main.
if(FINWING_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FINWING_FUZZ needs clang (e.g. the 'asan' preset: "
      "cmake --preset asan)")
  endif()
  target_compile_options(finwing_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()
