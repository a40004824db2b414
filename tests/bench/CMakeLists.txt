# Benchmarks: built, never run by CTest by default.
add_executable(bench_coarse bench_coarse.cpp)
target_link_libraries(bench_coarse PRIVATE stampforge_core)
stampforge_target_defaults(bench_coarse)
add_executable(bench_accurate bench_accurate.cpp)
target_link_libraries(bench_accurate PRIVATE stampforge_core)
stampforge_target_defaults(bench_accurate)
