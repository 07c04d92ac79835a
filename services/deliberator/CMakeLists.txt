# The deliberator's logic: skills, registry, knowledge graph and the four loops.
add_library(fsnav_deliberator STATIC
  src/skill.cpp
  src/builtin_skills.cpp
  src/skill_registry.cpp
  src/knowledge_graph.cpp
  src/settings.cpp
  src/deliberator.cpp
  src/loop_context.cpp
  src/recovery_loop.cpp
  src/frontier_loop.cpp
  src/rescan_loop.cpp
  src/floor_loop.cpp
  src/deliberator_node.cpp)
target_include_directories(fsnav_deliberator PUBLIC include PRIVATE src)
target_link_libraries(fsnav_deliberator PUBLIC fsnav_slow PRIVATE fsnav_vlm_reply fsnav_warnings)

add_executable(deliberator main.cpp)
target_link_libraries(deliberator PRIVATE fsnav_deliberator fsnav_vlm_client fsnav_common fsnav_warnings)
