# fsnav-map (tools/map): the top-down picture of one episode from the reactive base's
# episode log, and with --3d the perspective view of its 3-D map (map3d.bt). fsnav_map holds the
# rendering and the command line; OpenCV stays in render.cpp and render3d.cpp.
add_library(fsnav_map STATIC src/cli.cpp src/render.cpp src/render3d.cpp)
target_include_directories(fsnav_map PUBLIC include)
target_link_libraries(fsnav_map
  PUBLIC fsnav_common fsnav_episode_log fsnav_building fsnav_voxel_map
  PRIVATE fsnav_warnings OpenCV::core OpenCV::imgproc)

add_executable(fsnav-map main.cpp)
target_link_libraries(fsnav-map PRIVATE fsnav_map fsnav_warnings)
