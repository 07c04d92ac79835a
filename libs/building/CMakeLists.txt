# fsnav_building: a building in the fsnav-building/1 format (floors with navigable, solid and
# room masks, object boxes, stairs), its loader and writer, and the categories and room types
# a building may hold. Used by the simulator and by fsnav-map.
add_library(fsnav_building STATIC src/building.cpp src/categories.cpp src/loader.cpp)
target_include_directories(fsnav_building PUBLIC include)
target_link_libraries(fsnav_building PUBLIC fsnav_common PRIVATE fsnav_json_fields nlohmann_json::nlohmann_json fsnav_warnings)
