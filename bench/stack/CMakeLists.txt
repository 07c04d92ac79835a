# The whole stack's throughput: fresh stacks through their own fsnav-eval, CPU per service from /proc.
add_library(fsnav_bench_stack STATIC process_cpu.cpp)
target_include_directories(fsnav_bench_stack PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fsnav_bench_stack PRIVATE fsnav_warnings)
add_executable(bench_stack bench_stack.cpp)
target_link_libraries(bench_stack PRIVATE fsnav_bench_stack fsnav_common nlohmann_json::nlohmann_json fsnav_warnings)
add_dependencies(bench_stack fsnav-eval sim_bridge reactive_base memory_store verification_gate deliberator vlm_proxy)
