# fsnav_episode_log: the per-episode log format (fsnav-episode-log/1): written by the
# reactive base, read by fsnav-map and fsnav-eval's audit.
add_library(fsnav_episode_log STATIC src/episode_log.cpp src/log_dir.cpp)
target_include_directories(fsnav_episode_log PUBLIC include)
target_link_libraries(fsnav_episode_log
  PUBLIC fsnav_common
  PRIVATE fsnav_json_fields fsnav_warnings nlohmann_json::nlohmann_json OpenCV::core OpenCV::imgcodecs)
