fsnav_test(map episode_log LIBS fsnav_reactive)
fsnav_test(map render LIBS fsnav_map)
fsnav_test(map malformed LIBS fsnav_map)
add_dependencies(test_map_malformed fsnav-map)  # ExecutableExitCodes runs the binary
