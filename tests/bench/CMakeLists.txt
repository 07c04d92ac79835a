# The benchmarks' own parts that can be wrong without being slow.
fsnav_test(bench process_cpu LIBS fsnav_bench_stack)
