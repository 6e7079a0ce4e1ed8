# libFuzzer targets (configure with -DFM_FUZZ=ON and clang: the preset
# "fuzz"), and their bounded runs in the test suite: every target from its
# seed corpus in tests/fuzz/corpus/TARGET for a fixed number of runs; any
# crash, hang (a run over 10 s), leak or sanitizer report fails the test.
set(FM_FUZZ_TARGETS fuzz_matches fuzz_covariances fuzz_options fuzz_estimate
    fuzz_geometry)
# Runs per target in the suite, 1.5 million in all, and the longest input
# (the parsers write a file per run, in /dev/shm: short inputs keep them
# fast).
set(FM_FUZZ_RUNS_fuzz_matches 300000)
set(FM_FUZZ_RUNS_fuzz_covariances 300000)
set(FM_FUZZ_RUNS_fuzz_options 300000)
set(FM_FUZZ_RUNS_fuzz_geometry 600000)
set(FM_FUZZ_RUNS_fuzz_estimate 2000)
set(FM_FUZZ_LEN_fuzz_matches 512)
set(FM_FUZZ_LEN_fuzz_covariances 512)
set(FM_FUZZ_LEN_fuzz_options 256)
set(FM_FUZZ_LEN_fuzz_geometry 2048)
set(FM_FUZZ_LEN_fuzz_estimate 4096)

foreach(t ${FM_FUZZ_TARGETS})
  add_executable(${t} ${t}.c)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${t} PRIVATE fm_warnings)
  add_test(NAME ${t}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh
            $<TARGET_FILE:${t}> ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}
            ${FM_FUZZ_RUNS_${t}} -max_len=${FM_FUZZ_LEN_${t}})
  set_tests_properties(${t} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
# The file parsers of the tools link the tools' helpers (and through them
# the shared library); the others the library itself.
foreach(t fuzz_matches fuzz_covariances)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/cli)
  target_link_libraries(${t} PRIVATE fm_cli_common)
endforeach()
# fuzz_covariances compiles fmatrix.c in (its main renamed): the tool's
# other sources come along.
get_target_property(fm_fmatrix_sources fmatrix_tool SOURCES)
list(FILTER fm_fmatrix_sources EXCLUDE REGEX "fmatrix\\.c$")
list(TRANSFORM fm_fmatrix_sources PREPEND ${PROJECT_SOURCE_DIR}/cli/)
target_sources(fuzz_covariances PRIVATE ${fm_fmatrix_sources})
target_link_libraries(fuzz_covariances PRIVATE Threads::Threads)
foreach(t fuzz_options fuzz_estimate fuzz_geometry)
  target_link_libraries(${t} PRIVATE fmatrix_static)
endforeach()
