# A program built against an installed libfm:
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=/usr/local
cmake_minimum_required(VERSION 3.25)
project(fm_embed_example LANGUAGES C)

option(EXAMPLE_STATIC "Link the static library" OFF)
find_package(FMatrix 1 REQUIRED)

add_executable(embed embed.c)
if(EXAMPLE_STATIC)
  target_link_libraries(embed PRIVATE FMatrix::fmatrix_static)
else()
  target_link_libraries(embed PRIVATE FMatrix::fmatrix)
endif()
