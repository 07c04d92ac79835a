# What two or more parts share, one library per folder: folder = library (fsnav_<folder>) =
# namespace (fsnav::<folder>) = include root (fsnav/<folder>/). A service's own headers are
# private to it and its tests (docs/architecture.md "Layers").
add_subdirectory(json_fields)
add_subdirectory(vlm_reply)
add_subdirectory(vlm_client)
add_subdirectory(slow)
add_subdirectory(episode_log)
add_subdirectory(building)
add_subdirectory(episodes)
add_subdirectory(launch)
add_subdirectory(voxel_map)
