# fsnav_sim_bridge: the simulated world (rendering, motion, scoring, perception, generator, oracle,
# lock-step service) over the buildings of fsnav_building (libs/building). main.cpp only
# wires it to the command line.
add_library(fsnav_sim_bridge STATIC
  src/cli.cpp
  src/column_segments.cpp
  src/episode_sampler.cpp
  src/episode_sets.cpp
  src/row_blocks.cpp
  src/motion.cpp
  src/generator.cpp
  src/navigation.cpp
  src/oracle.cpp
  src/perception.cpp
  src/renderer.cpp
  src/running_episode.cpp
  src/segmenter.cpp
  src/shading.cpp
  src/recall_audit.cpp
  src/service.cpp)
target_include_directories(fsnav_sim_bridge PUBLIC include PRIVATE src)
# The shading blocks are also built for AVX-512F (target_clones), which to GCC includes fused
# multiply-add: without this a block's eye + m·s would become one FMA, another rounding than
# the pixel pass's product and sum, and other bytes.
set_source_files_properties(src/row_blocks.cpp src/shading.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fvect-cost-model=dynamic")
target_link_libraries(fsnav_sim_bridge PUBLIC fsnav_building fsnav_episodes fsnav_common nlohmann_json::nlohmann_json
  PRIVATE fsnav_json_fields fsnav_warnings)

add_executable(sim_bridge main.cpp)
target_link_libraries(sim_bridge PRIVATE fsnav_sim_bridge fsnav_common fsnav_warnings)
