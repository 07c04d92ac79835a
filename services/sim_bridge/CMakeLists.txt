add_executable(sim_bridge main.cpp)
target_link_libraries(sim_bridge PRIVATE fsnav_common fsnav_warnings)
