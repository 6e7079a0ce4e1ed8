# Benchmarks: built with the project, run by hand (they are not tests).
#   build/bench/bench_speed [SECONDS]       time per call of every method
#   bench/compare_opencv.py, bench/accuracy.py   peers and the KCR bound
add_executable(bench_speed bench_speed.c)
target_link_libraries(bench_speed PRIVATE fmatrix fm_warnings)
