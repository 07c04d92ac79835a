add_executable(fsnav-ctl main.cpp)
target_link_libraries(fsnav-ctl PRIVATE fsnav_vlm_client fsnav_warnings)
