add_executable(fsnav-launch main.cpp)
target_link_libraries(fsnav-launch PRIVATE fsnav_launch fsnav_warnings)
