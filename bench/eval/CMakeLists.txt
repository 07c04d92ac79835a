add_executable(bench_eval eval_bench.cpp)
target_link_libraries(bench_eval PRIVATE fsnav_eval benchmark::benchmark fsnav_warnings)
