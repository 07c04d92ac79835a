# fsnav_json_fields: typed reads of JSON fields whose errors name the file (and line) and
# the field: the one validator under every fsnav JSON format (fsnav-building/1,
# fsnav-episodes/1, fsnav-episode-log/1, fsnav-eval's results records).
add_library(fsnav_json_fields STATIC src/json_fields.cpp)
target_include_directories(fsnav_json_fields PUBLIC include)
target_link_libraries(fsnav_json_fields PUBLIC nlohmann_json::nlohmann_json PRIVATE fsnav_warnings)
