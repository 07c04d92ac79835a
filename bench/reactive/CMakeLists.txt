add_executable(bench_reactive bench_reactive.cpp)
target_include_directories(bench_reactive PRIVATE ${PROJECT_SOURCE_DIR}/tests/reactive)
target_link_libraries(bench_reactive PRIVATE fsnav_reactive fsnav_common fsnav_warnings)
target_compile_definitions(bench_reactive PRIVATE FSNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
