# Benchmarks: built with the project, run by hand (they are not tests).
#   build/bench/bench_linear [SECONDS]
add_executable(bench_linear bench_linear.c)
target_link_libraries(bench_linear PRIVATE fmatrix fm_warnings)
