find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search segmentation)

add_library(fsnav_reactive_base STATIC
  src/arbiter.cpp
  src/base_node.cpp
  src/config.cpp
  src/decision_maker.cpp
  src/detection.cpp
  src/episode_recorder.cpp
  src/floor_maps.cpp
  src/floor_planes.cpp
  src/floor_stall.cpp
  src/floor_state.cpp
  src/frontiers.cpp
  src/gate_ledger.cpp
  src/gate_requests.cpp
  src/mask.cpp
  src/memory_writer.cpp
  src/messages.cpp
  src/names.cpp
  src/object_map.cpp
  src/occupancy_map.cpp
  src/path_follower.cpp
  src/planner.cpp
  src/reactive_base.cpp
  src/rgb_input.cpp
  src/searched_map.cpp
  src/slow_layer_waits.cpp
  src/stair_axis.cpp
  src/stair_controller.cpp
  src/step_pairing.cpp
  src/travel_distance.cpp
  src/target_suppression.cpp
  src/trigger_audit.cpp
  src/trigger_manager.cpp
  src/triggers.cpp
  src/value_map.cpp
  src/view_scan.cpp)
target_include_directories(fsnav_reactive_base PUBLIC include)
target_link_libraries(fsnav_reactive_base
  PUBLIC fsnav_common fsnav_episode_log Eigen3::Eigen
  PRIVATE fsnav_warnings OpenCV::core OpenCV::imgproc spdlog::spdlog)
# PCL stays inside object_map.cpp. /usr/include must not become an -isystem path (it breaks
# the C++ library's #include_next of math.h), so only PCL's own folders are added.
set(pcl_include_dirs ${PCL_INCLUDE_DIRS})
list(REMOVE_ITEM pcl_include_dirs /usr/include)
target_include_directories(fsnav_reactive_base SYSTEM PRIVATE ${pcl_include_dirs})
target_link_libraries(fsnav_reactive_base PRIVATE ${PCL_LIBRARIES})

add_executable(reactive_base main.cpp)
target_link_libraries(reactive_base PRIVATE fsnav_reactive_base fsnav_common fsnav_warnings)
