# C unit tests: each program links the static library (so that it may use
# internals) and exits non-zero on a failed check.
set(FM_C_TESTS test_linear test_degenerate test_geometry test_options
    test_cubic test_synth test_noise test_threads
    test_qr test_param test_criteria test_nonlinear test_nlopt_agreement
    test_null test_range test_robust test_option_readers
    test_report test_uncertainty test_fdiff test_distances test_gric
    test_reconstruct test_affine test_bad_input test_threads_robust
    test_subsets)
add_library(fm_test_support STATIC scenes.c)
target_link_libraries(fm_test_support PUBLIC fmatrix_static PRIVATE fm_warnings)
target_include_directories(fm_test_support PRIVATE ${PROJECT_SOURCE_DIR}/libfm)

foreach(t ${FM_C_TESTS})
  add_executable(${t} ${t}.c)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/libfm)
  target_link_libraries(${t} PRIVATE fm_test_support fmatrix_static
                                     fm_warnings)
  add_test(NAME ${t} COMMAND ${t})
endforeach()

target_link_libraries(test_qr PRIVATE PkgConfig::FM_LAPACKE)
target_link_libraries(test_cubic PRIVATE PkgConfig::FM_LAPACKE)
target_link_libraries(test_reconstruct PRIVATE PkgConfig::FM_LAPACKE)
find_package(Threads REQUIRED)
target_link_libraries(test_threads PRIVATE Threads::Threads)
target_link_libraries(test_threads_robust PRIVATE Threads::Threads)

# Needs a locale with a decimal comma; skipped without one.
add_executable(test_locale test_locale.c)
target_include_directories(test_locale PRIVATE ${PROJECT_SOURCE_DIR}/libfm)
target_link_libraries(test_locale PRIVATE fmatrix_static fm_warnings)
add_test(NAME test_locale COMMAND test_locale)
set_tests_properties(test_locale PROPERTIES SKIP_RETURN_CODE 77)

# Real data from the shared folder beside the checkout; skipped without it.
add_executable(test_realdata test_realdata.c)
target_link_libraries(test_realdata PRIVATE fmatrix fm_warnings)
add_test(NAME test_realdata COMMAND test_realdata ${FM_TEST_DATA})
set_tests_properties(test_realdata PROPERTIES SKIP_RETURN_CODE 77)

# Command-line cases (tests/cli/cli_tests.sh), one CTest test each.
if(FM_BUILD_CLI)
  set(FM_CLI_CASES help version golden pipeline nonlinear stdin json comments bad-lines
      binary-input write-errors locale
      missing-file too-few degenerate usage equals-form fmsynth mask
      robust-json option-not-read batch batch-parallel example-outliers
      uncertainty fdiff fmscore gric reconstruct affine)
  foreach(c ${FM_CLI_CASES})
    add_test(NAME cli_${c}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.sh
              $<TARGET_FILE_DIR:fmatrix_tool> ${PROJECT_SOURCE_DIR} ${c})
  endforeach()
endif()

# Documentation consistency with the options table.
add_executable(list_options list_options.c)
target_link_libraries(list_options PRIVATE fmatrix fm_warnings)
if(FM_BUILD_CLI)
  add_test(NAME docs_consistency
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_tests.sh
            $<TARGET_FILE:list_options> $<TARGET_FILE_DIR:fmatrix_tool>
            ${PROJECT_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# The installed package works from a moved prefix, both ways. (Not under the
# sanitizers: an instrumented library cannot be loaded by the plain example.)
if(NOT FM_SANITIZE)
  add_test(NAME install_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

# The libFuzzer targets and their bounded runs (preset "fuzz").
if(FM_FUZZ)
  add_subdirectory(fuzz)
endif()

# The ABI against the committed baseline (tests/abi_test.sh; Debian:
# abigail-tools), on the plain build only: the baseline is of it.
find_program(FM_ABIDW abidw)
find_program(FM_ABIDIFF abidiff)
if(NOT FM_SANITIZE AND NOT FM_FUZZ AND NOT FM_TSAN)
  if(FM_ABIDW AND FM_ABIDIFF)
    add_test(NAME abi_compatible
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/abi_test.sh
              $<TARGET_FILE:fmatrix> ${PROJECT_SOURCE_DIR})
  else()
    message(STATUS "abidw/abidiff not found: the ABI check is not run")
  endif()
endif()

# Golden --json outputs of fixed inputs and methods (tests/golden_test.sh).
if(FM_BUILD_CLI)
  add_test(NAME golden_json
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.sh
            $<TARGET_FILE_DIR:fmatrix_tool> ${PROJECT_SOURCE_DIR})
endif()

# The C tests and the command-line cases again under valgrind (label
# "valgrind", the test preset of that name; the default preset leaves them
# out): any memory error or leak fails. The tools run through wrappers.
find_program(FM_VALGRIND valgrind)
if(FM_VALGRIND AND NOT FM_SANITIZE AND NOT FM_FUZZ AND NOT FM_TSAN)
  set(FM_VALGRIND_RUN ${FM_VALGRIND} -q --error-exitcode=99 --leak-check=full
      --errors-for-leak-kinds=definite,indirect,possible)
  set(FM_TEST_ARGS_test_realdata ${FM_TEST_DATA})
  # The statistical sweeps take minutes under valgrind: they run under the
  # sanitizers only (preset asan).
  set(FM_VALGRIND_SKIP test_criteria test_nlopt_agreement test_nonlinear
      test_robust)
  foreach(t ${FM_C_TESTS} test_locale test_realdata)
    if(t IN_LIST FM_VALGRIND_SKIP)
      continue()
    endif()
    add_test(NAME valgrind_${t}
      COMMAND ${FM_VALGRIND_RUN} $<TARGET_FILE:${t}> ${FM_TEST_ARGS_${t}})
    set_tests_properties(valgrind_${t} PROPERTIES LABELS valgrind
                         SKIP_RETURN_CODE 77)
  endforeach()
  # valgrind computes long double in 64 bits and mishandles the edge of the
  # double range, so these two tests' numerical checks fail under it: only
  # its memory errors ("==PID== ...") count.
  set_tests_properties(valgrind_test_cubic valgrind_test_range PROPERTIES
    PASS_REGULAR_EXPRESSION "checks, [0-9]+ failed"
    FAIL_REGULAR_EXPRESSION "==[0-9]+== ")
  if(FM_BUILD_CLI)
    string(REPLACE ";" " " run "${FM_VALGRIND_RUN}")
    foreach(tool ${FM_CLI_TOOLS})
      file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/valgrind-bin/${tool}
        CONTENT "#!/bin/sh\nexec ${run} $<TARGET_FILE:${tool}_tool> \"$@\"\n"
        FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
                         GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
    endforeach()
    foreach(c ${FM_CLI_CASES})
      add_test(NAME valgrind_cli_${c}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.sh
                ${CMAKE_CURRENT_BINARY_DIR}/valgrind-bin ${PROJECT_SOURCE_DIR}
                ${c})
      set_tests_properties(valgrind_cli_${c} PROPERTIES LABELS valgrind)
    endforeach()
  endif()
endif()

# Peak memory per match of every method through fmatrix (tests/memory_test.py;
# bench/memory_scale.py for larger n), on the plain build only: the
# sanitizers' and valgrind's own memory would be measured too.
find_program(FM_PYTHON3 python3)
if(FM_BUILD_CLI AND FM_PYTHON3 AND NOT FM_SANITIZE AND NOT FM_FUZZ AND
   NOT FM_TSAN)
  add_test(NAME memory_per_match
    COMMAND ${FM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/memory_test.py
            $<TARGET_FILE_DIR:fmatrix_tool> ${PROJECT_SOURCE_DIR})
endif()
