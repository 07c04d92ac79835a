# fsnav_eval: episodes, arms, the run loop, the DDS stack client, statistics and the
# report; src/cli.cpp is the command line, main.cpp only calls it.
add_library(fsnav_eval STATIC
  src/arms.cpp
  src/audit.cpp
  src/charts.cpp
  src/cli.cpp
  src/commands.cpp
  src/episodes.cpp
  src/eval_config.cpp
  src/record.cpp
  src/report.cpp
  src/results_file.cpp
  src/run_comparison.cpp
  src/runner.cpp
  src/stack_client.cpp
  src/stats.cpp)
target_include_directories(fsnav_eval PUBLIC include PRIVATE src)
target_link_libraries(fsnav_eval PUBLIC fsnav_common fsnav_episodes fsnav_episode_log fsnav_json_fields nlohmann_json::nlohmann_json
  PRIVATE fsnav_launch fsnav_warnings)

add_executable(fsnav-eval main.cpp)
target_link_libraries(fsnav-eval PRIVATE fsnav_eval fsnav_warnings)
