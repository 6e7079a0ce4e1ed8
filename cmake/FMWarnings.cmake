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

# libFuzzer's coverage instrumentation everywhere, with the sanitizers; the
# fuzz targets themselves link with -fsanitize=fuzzer (tests/fuzz).
if(FM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(FM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
