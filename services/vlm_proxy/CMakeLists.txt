add_executable(vlm_proxy main.cpp)
target_link_libraries(vlm_proxy PRIVATE fsnav_common fsnav_warnings)
