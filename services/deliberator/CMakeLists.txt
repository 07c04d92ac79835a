add_executable(deliberator main.cpp)
target_link_libraries(deliberator PRIVATE fsnav_common fsnav_warnings)
