add_executable(bench_memory bench_memory.cpp)
target_include_directories(bench_memory PRIVATE ${PROJECT_SOURCE_DIR}/tests/memory)
target_link_libraries(bench_memory PRIVATE fsnav_memory fsnav_warnings)
