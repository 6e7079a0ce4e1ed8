# The Octave/MATLAB front end: MEX functions built with mkoctfile --mex
# against the build tree's library, with the .m help files copied beside
# them, so that addpath('build/octave') gives everything; the tests; and
# the Octave package tarball (target fm_octave_package).
find_program(FM_MKOCTFILE mkoctfile)
find_program(FM_OCTAVE_CLI octave-cli)
if(NOT FM_MKOCTFILE OR NOT FM_OCTAVE_CLI)
  if(FM_BUILD_OCTAVE STREQUAL "ON")
    message(FATAL_ERROR "FM_BUILD_OCTAVE=ON needs mkoctfile and octave-cli "
                        "(Debian: apt-get install octave liboctave-dev)")
  endif()
  message(STATUS "Octave not found: the Octave front end is not built")
  return()
endif()
message(STATUS "Octave front end: ${FM_MKOCTFILE}")

set(FM_MEX_FUNCTIONS fm_estimate fm_synth fm_epipoles fm_epipolar_lines
    fm_distances fm_closest_singular fm_from_projections fm_from_motion
    fm_options fm_version fm_diff fm_cameras fm_triangulate)
set(src ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(mex_cflags "-std=c99 -Wall -Wextra -pedantic")
if(FM_WERROR)
  string(APPEND mex_cflags " -Werror")
endif()
set(mex_ldflags "")
if(FM_SANITIZE)
  string(APPEND mex_cflags " -fsanitize=address,undefined -fno-omit-frame-pointer")
  set(mex_ldflags "-fsanitize=address,undefined")
endif()
set(mkoct ${CMAKE_COMMAND} -E env "CFLAGS=${mex_cflags}" "LDFLAGS=${mex_ldflags}"
    ${FM_MKOCTFILE} --mex -I${PROJECT_SOURCE_DIR}/libfm)

# The shared helpers once, then one MEX per function (distinct object
# names, so parallel builds do not collide).
add_custom_command(OUTPUT ${out}/fm_mex.o
  COMMAND ${mkoct} -c ${src}/fm_mex.c -o ${out}/fm_mex.o
  DEPENDS ${src}/fm_mex.c ${src}/fm_mex.h
  WORKING_DIRECTORY ${out} VERBATIM)
set(outputs)
foreach(f ${FM_MEX_FUNCTIONS})
  add_custom_command(OUTPUT ${out}/${f}.mex
    COMMAND ${mkoct} -o ${out}/${f}.mex ${src}/${f}.c ${out}/fm_mex.o
            -L$<TARGET_FILE_DIR:fmatrix> -lfmatrix
            -Wl,-rpath,$<TARGET_FILE_DIR:fmatrix>
    DEPENDS ${src}/${f}.c ${src}/fm_mex.h ${out}/fm_mex.o fmatrix
    WORKING_DIRECTORY ${out} VERBATIM)
  list(APPEND outputs ${out}/${f}.mex)
endforeach()
file(GLOB m_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inst/*.m)
foreach(m ${m_files})
  get_filename_component(name ${m} NAME)
  add_custom_command(OUTPUT ${out}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${m} ${out}/${name}
    DEPENDS ${m} VERBATIM)
  list(APPEND outputs ${out}/${name})
endforeach()
add_custom_target(fm_octave ALL DEPENDS ${outputs})

# The package tarball for `pkg install`.
configure_file(DESCRIPTION.in ${out}/package/DESCRIPTION.out @ONLY)
add_custom_target(fm_octave_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DDEST=${out}/package
          -DVERSION=${PROJECT_VERSION}
          -DDESCRIPTION=${out}/package/DESCRIPTION.out
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package.cmake
  BYPRODUCTS ${out}/package/fmatrix-${PROJECT_VERSION}.tar.gz VERBATIM)

if(FM_BUILD_TESTS)
  # The %!test and %!error blocks of every .m file, one CTest test each.
  set(octave_run ${FM_OCTAVE_CLI} --no-gui --norc --no-history --eval)
  set(octave_setup "addpath('${out}'); warning('off', 'Octave:gnuplot-graphics'); graphics_toolkit('gnuplot');")
  foreach(m ${m_files})
    get_filename_component(name ${m} NAME_WE)
    add_test(NAME octave_${name}
      COMMAND ${octave_run} "${octave_setup} [n, m] = test('${name}', 'quiet', stdout); printf('%s: %d of %d passed\\n', '${name}', n, m); exit(n != m || m == 0);")
  endforeach()
  # Script tests in tests/octave.
  foreach(t test_agrees_with_c test_arguments test_help test_plot_png
            test_info_json)
    add_test(NAME octave_${t}
      COMMAND ${octave_run} "${octave_setup} addpath('${PROJECT_SOURCE_DIR}/tests/octave'); ${t}('$<TARGET_FILE_DIR:fmatrix_tool>', '${PROJECT_SOURCE_DIR}', '${FM_TEST_DATA}');"
      WORKING_DIRECTORY ${out})
  endforeach()
  set_tests_properties(octave_test_plot_png PROPERTIES SKIP_RETURN_CODE 77)
  # The package: built, then installed with pkg install against an installed
  # libfmatrix.
  add_test(NAME octave_package_build
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target fm_octave_package)
  add_test(NAME octave_package_install
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/octave_package_test.sh
            ${PROJECT_BINARY_DIR}
            ${out}/package/fmatrix-${PROJECT_VERSION}.tar.gz)
  set_tests_properties(octave_package_build PROPERTIES FIXTURES_SETUP octave_tarball)
  set_tests_properties(octave_package_install PROPERTIES FIXTURES_REQUIRED octave_tarball)
endif()

# Under the sanitizers Octave, itself uninstrumented, loads their runtimes
# first; its own allocations are not checked for leaks. The package tests,
# which run CMake and the compiler, are left to the plain build.
if(FM_BUILD_TESTS AND FM_SANITIZE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so
                  OUTPUT_VARIABLE ubsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_property(octave_tests DIRECTORY PROPERTY TESTS)
  list(REMOVE_ITEM octave_tests octave_package_build octave_package_install)
  set_tests_properties(octave_package_build octave_package_install
                       PROPERTIES DISABLED TRUE)
  set_tests_properties(${octave_tests} PROPERTIES ENVIRONMENT
    "LD_PRELOAD=${asan_runtime}:${ubsan_runtime};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
