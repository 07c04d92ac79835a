# fsnav_episodes: the `fsnav-episodes/1` format (one episode per JSON line): its record,
# writer and the one parser. Written by the sim's sampler and built-in sets, read by the
# sim and by fsnav-eval.
add_library(fsnav_episodes STATIC src/episodes.cpp)
target_include_directories(fsnav_episodes PUBLIC include)
target_link_libraries(fsnav_episodes PUBLIC fsnav_json_fields PRIVATE fsnav_building fsnav_warnings)
