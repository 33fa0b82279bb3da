# Compiler flags shared by every finwing target.
add_library(finwing_flags INTERFACE)
target_compile_options(finwing_flags INTERFACE -Wall -Wextra -Wpedantic)
if(FINWING_SANITIZE)
  target_compile_options(finwing_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(finwing_flags INTERFACE -fsanitize=address,undefined)
endif()
