# Chaos figures: the whole stack under the launcher, parts of it killed on purpose.
add_executable(bench_fallback_latency bench_fallback_latency.cpp)
target_link_libraries(bench_fallback_latency PRIVATE fsnav_test_support fsnav_launch fsnav_eval fsnav_sim_bridge fsnav_warnings)
add_dependencies(bench_fallback_latency sim_bridge reactive_base memory_store verification_gate deliberator vlm_proxy)
