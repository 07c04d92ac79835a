# fsnav_voxel_map: the 3-D occupancy map (an OctoMap OcTree behind our own interface) and its
# .bt files: built by memory_store from keyframe depth, read by fsnav-map's 3-D view. The
# OctoMap headers stay inside src/voxel_map.cpp.
add_library(fsnav_voxel_map STATIC src/voxel_map.cpp src/bt_check.cpp)
target_include_directories(fsnav_voxel_map PUBLIC include)
target_include_directories(fsnav_voxel_map SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(fsnav_voxel_map PUBLIC fsnav_common PRIVATE ${OCTOMAP_LIBRARIES} fsnav_warnings)
