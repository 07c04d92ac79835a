fsnav_test(map episode_log LIBS fsnav_reactive_base)
fsnav_test(map render LIBS fsnav_map)
fsnav_test(map malformed LIBS fsnav_map)
add_dependencies(test_map_malformed fsnav-map)  # ExecutableExitCodes runs the binary
fsnav_test(map map3d LIBS fsnav_map fsnav_voxel_map fsnav_memory_store fsnav_sim_bridge)  # bt2vrml: a rendered 2-floor map
