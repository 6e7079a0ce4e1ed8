cmake_minimum_required(VERSION 3.25)

# The version lives in one place: the public header.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/libfm/fm_base.h" _fm_version_lines
     REGEX "^#define FM_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _fm_version_lines)
  if(_line MATCHES "^#define FM_VERSION_(MAJOR|MINOR|PATCH) +([0-9]+)")
    set(FM_VERSION_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  endif()
endforeach()

project(libfm
  VERSION ${FM_VERSION_MAJOR}.${FM_VERSION_MINOR}.${FM_VERSION_PATCH}
  DESCRIPTION "Fundamental matrix estimation for two uncalibrated views"
  LANGUAGES C)

option(FM_BUILD_CLI "Build the command-line tools" ON)
option(FM_BUILD_TESTS "Build the tests (CTest)" ON)
option(FM_BUILD_BENCH "Build the benchmarks" ON)
option(FM_WERROR "Treat compiler warnings as errors" OFF)
option(FM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FM_FUZZ "Build the libFuzzer targets, everything instrumented (clang)" OFF)
option(FM_TSAN "Build with ThreadSanitizer" OFF)
set(FM_BUILD_OCTAVE AUTO CACHE STRING
    "Build the Octave/MATLAB MEX front end: ON, OFF or AUTO (when found)")
set_property(CACHE FM_BUILD_OCTAVE PROPERTY STRINGS AUTO ON OFF)
set(FM_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/kusvod2" CACHE PATH
    "Folder of the kusvod2 correspondence sets (tests skip without it)")

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/FMWarnings.cmake)
include(cmake/FMDependencies.cmake)

add_subdirectory(libfm)
if(FM_BUILD_CLI)
  add_subdirectory(cli)
endif()
add_subdirectory(man)
if(FM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# With the sanitizers, Octave runs with their runtimes preloaded
# (octave/CMakeLists.txt); not with the fuzzing or thread instrumentation.
if(NOT FM_BUILD_OCTAVE STREQUAL "OFF" AND NOT FM_FUZZ AND NOT FM_TSAN)
  add_subdirectory(octave)
endif()
