# Compiler flags shared by every target of the project.
add_library(fm_warnings INTERFACE)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(fm_warnings INTERFACE -Wall -Wextra -pedantic
    -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wpointer-arith)
  if(FM_WERROR)
    target_compile_options(fm_warnings INTERFACE -Werror)
  endif()
endif()

if(FM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
