add_library(fsnav_memory_store STATIC
  src/coordinate_memory.cpp
  src/keyframe_store.cpp
  src/memory_config.cpp
  src/memory_node.cpp
  src/memory_reads.cpp
  src/memory_service.cpp
  src/map_archive.cpp
  src/map_writes.cpp
  src/montage.cpp
  src/query_queue.cpp
  src/semantic_grid.cpp
  src/view_ranking.cpp)
target_include_directories(fsnav_memory_store PUBLIC include)
target_link_libraries(fsnav_memory_store PUBLIC fsnav_common fsnav_voxel_map fsnav_episode_log PRIVATE fsnav_warnings)

add_executable(memory_store main.cpp)
target_link_libraries(memory_store PRIVATE fsnav_memory_store fsnav_common fsnav_warnings)
